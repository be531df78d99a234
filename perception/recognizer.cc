#include "perception/recognizer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <flann/flann.hpp>
#include <map>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <stdexcept>

#include "core/atomic_file.h"

namespace seekbench::perception {

void RecognizerParams::Validate() const {
  auto fail = [](const std::string& w) { throw std::invalid_argument("recognizer: " + w); };
  if (neighbours < 1) fail("neighbours must be >= 1");
  if (!(geometry_temperature > 0)) fail("geometry_temperature must be > 0");
  if (!(geometry_weight >= 0 && appearance_weight >= 0 && geometry_weight + appearance_weight > 0))
    fail("geometry_weight and appearance_weight must be >= 0, not both 0");
  if (top_k < 1) fail("top_k must be >= 1");
  if (!(max_geometry_distance > 0)) fail("max_geometry_distance must be > 0");
}

struct Recognizer::Impl {
  std::vector<std::string> labels;  // sorted
  FeatureParams features;
  std::string provenance;
  std::vector<std::string> training_homes;
  cv::Mat vfh;         // views x kVfhBins, CV_32F
  cv::Mat log_extent;  // views x 3, CV_32F
  std::vector<int> view_label;
  double vfh_scale{1}, extent_scale{1};  // median nearest-other-view distances
  cv::Ptr<cv::ml::RTrees> forest;        // appearance: log extents, colour histogram
  cv::Ptr<cv::ml::RTrees> shape_forest;  // geometry: log extents, VFH, HOG
  cv::Mat descriptor;        // views x (kVfhBins + 3): the scaled VFH and weighted log extents
  int appearance_length{0};  // AppearanceLength(features), fixed once the features are
  std::unique_ptr<flann::Index<flann::L2<float>>> index;

  std::vector<float> Descriptor(const float* h, const float* e) const {
    std::vector<float> d(kVfhBins + 3);
    for (int i = 0; i < kVfhBins; ++i) d[i] = static_cast<float>(h[i] / vfh_scale);
    for (int i = 0; i < 3; ++i)
      d[kVfhBins + i] = static_cast<float>(features.extent_weight * e[i] / extent_scale);
    return d;
  }

  void BuildIndex() {
    appearance_length = AppearanceLength(features);
    descriptor = cv::Mat(vfh.rows, kVfhBins + 3, CV_32F);
    for (int r = 0; r < vfh.rows; ++r) {
      const auto d = Descriptor(vfh.ptr<float>(r), log_extent.ptr<float>(r));
      std::copy(d.begin(), d.end(), descriptor.ptr<float>(r));
    }
    flann::Matrix<float> data(reinterpret_cast<float*>(descriptor.data), descriptor.rows,
                              descriptor.cols);
    index =
        std::make_unique<flann::Index<flann::L2<float>>>(data, flann::KDTreeSingleIndexParams(16));
    index->buildIndex();
  }
};

namespace {

Eigen::Vector3f LogExtent(const Eigen::Vector3d& e) {
  return e.cwiseMax(0.005).array().log().cast<float>();
}

// The forests' inputs: the log extents, then the VFH and the HOG (geometry) or the colour
// histogram (appearance).
cv::Mat GeometryRow(const Eigen::Vector3f& log_extent, const std::vector<float>& vfh,
                    const std::vector<float>& appearance) {
  cv::Mat row(1, 3 + kVfhBins + static_cast<int>(appearance.size()) - kColourBins, CV_32F);
  float* out = row.ptr<float>();
  out = std::copy(log_extent.data(), log_extent.data() + 3, out);
  out = std::copy(vfh.begin(), vfh.end(), out);
  std::copy(appearance.begin() + kColourBins, appearance.end(), out);
  return row;
}

cv::Mat AppearanceRow(const Eigen::Vector3f& log_extent, const std::vector<float>& appearance) {
  cv::Mat row(1, 3 + kColourBins, CV_32F);
  float* out = row.ptr<float>();
  out = std::copy(log_extent.data(), log_extent.data() + 3, out);
  std::copy(appearance.begin(), appearance.begin() + kColourBins, out);
  return row;
}

cv::Ptr<cv::ml::RTrees> TrainForest(const cv::Mat& rows, const cv::Mat& responses,
                                    const RandomForestParams& rf, double variables) {
  cv::Ptr<cv::ml::RTrees> forest = cv::ml::RTrees::create();
  forest->setMaxDepth(rf.max_depth);
  forest->setMinSampleCount(2);
  forest->setActiveVarCount(std::max(1, static_cast<int>(std::lround(variables * rows.cols))));
  forest->setCalculateVarImportance(false);
  forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, rf.trees, 0));
  forest->train(cv::ml::TrainData::create(rows, cv::ml::ROW_SAMPLE, responses));
  return forest;
}

// Per label, the log of the forest's (smoothed) vote share; its best label in *best.
std::vector<float> ForestScores(const cv::ml::RTrees& forest, const cv::Mat& row, int labels,
                                double weight, int* best) {
  cv::Mat votes;
  forest.getVotes(row, votes, 0);
  // Row 0 holds the class ids, row 1 the votes.
  std::vector<double> count(labels, 0.0);
  double total = 0;
  for (int c = 0; c < votes.cols; ++c) {
    const int l = votes.at<int>(0, c);
    if (l >= 0 && l < labels) count[l] = votes.at<int>(1, c), total += count[l];
  }
  std::vector<float> score(labels);
  *best = 0;
  for (int l = 0; l < labels; ++l) {
    score[l] = static_cast<float>(weight * std::log((count[l] + 0.5) / (total + 0.5 * labels)));
    if (count[l] > count[*best]) *best = l;
  }
  return score;
}

// Median over views of the distance to the nearest other view of the same label.
double MedianSameLabelDistance(const cv::Mat& rows, const std::vector<int>& label) {
  std::vector<double> d;
  for (int i = 0; i < rows.rows; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < rows.rows; ++j) {
      if (i == j || label[i] != label[j]) continue;
      best = std::min(best, cv::norm(rows.row(i), rows.row(j), cv::NORM_L2));
    }
    if (std::isfinite(best)) d.push_back(best);
  }
  if (d.empty()) return 1.0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return std::max(1e-6, d[d.size() / 2]);
}

}  // namespace

Recognizer::Recognizer() = default;
Recognizer::~Recognizer() = default;
Recognizer::Recognizer(const Recognizer&) = default;
Recognizer& Recognizer::operator=(const Recognizer&) = default;

bool Recognizer::empty() const { return !impl_; }
const std::vector<std::string>& Recognizer::labels() const {
  static const std::vector<std::string> kNone;
  return impl_ ? impl_->labels : kNone;
}

int Recognizer::LabelIndex(const std::string& label) const {
  const std::vector<std::string>& all = labels();
  const auto it = std::lower_bound(all.begin(), all.end(), label);
  return it != all.end() && *it == label ? static_cast<int>(it - all.begin()) : -1;
}
const std::string& Recognizer::provenance() const {
  static const std::string kNone;
  return impl_ ? impl_->provenance : kNone;
}
const std::vector<std::string>& Recognizer::training_homes() const {
  static const std::vector<std::string> kNone;
  return impl_ ? impl_->training_homes : kNone;
}

const FeatureParams& Recognizer::feature_params() const {
  static const FeatureParams kDefault;
  return impl_ ? impl_->features : kDefault;
}
int Recognizer::views() const { return impl_ ? impl_->vfh.rows : 0; }

Recognizer Recognizer::Train(const std::vector<LabelledView>& views, const FeatureParams& fp,
                             const RandomForestParams& rf, std::string provenance,
                             std::vector<std::string> training_homes) {
  const int app_len = AppearanceLength(fp);
  auto impl = std::make_shared<Impl>();
  impl->features = fp;
  impl->provenance = std::move(provenance);
  impl->training_homes = std::move(training_homes);
  std::vector<const LabelledView*> usable;
  for (const auto& v : views) {
    if (static_cast<int>(v.features.vfh.size()) == kVfhBins &&
        static_cast<int>(v.features.appearance.size()) == app_len)
      usable.push_back(&v);
  }
  if (usable.empty()) throw std::invalid_argument("Recognizer::Train: no usable view");
  for (const auto* v : usable) impl->labels.push_back(v->label);
  std::sort(impl->labels.begin(), impl->labels.end());
  impl->labels.erase(std::unique(impl->labels.begin(), impl->labels.end()), impl->labels.end());
  const int n = static_cast<int>(usable.size());
  impl->vfh = cv::Mat(n, kVfhBins, CV_32F);
  impl->log_extent = cv::Mat(n, 3, CV_32F);
  cv::Mat geometry, appearance, responses(n, 1, CV_32S);
  for (int i = 0; i < n; ++i) {
    const auto& f = usable[i]->features;
    const int l = static_cast<int>(
        std::lower_bound(impl->labels.begin(), impl->labels.end(), usable[i]->label) -
        impl->labels.begin());
    impl->view_label.push_back(l);
    responses.at<int>(i) = l;
    std::copy(f.vfh.begin(), f.vfh.end(), impl->vfh.ptr<float>(i));
    const Eigen::Vector3f le = LogExtent(f.extent_m);
    std::copy(le.data(), le.data() + 3, impl->log_extent.ptr<float>(i));
    geometry.push_back(GeometryRow(le, f.vfh, f.appearance));
    appearance.push_back(AppearanceRow(le, f.appearance));
  }
  impl->vfh_scale = MedianSameLabelDistance(impl->vfh, impl->view_label);
  impl->extent_scale = MedianSameLabelDistance(impl->log_extent, impl->view_label);
  impl->BuildIndex();
  cv::setRNGSeed(static_cast<int>(rf.seed & 0x7fffffff));
  impl->forest = TrainForest(appearance, responses, rf, rf.appearance_variables);
  impl->shape_forest = TrainForest(geometry, responses, rf, rf.geometry_variables);
  Recognizer r;
  r.impl_ = std::move(impl);
  return r;
}

void Recognizer::Save(const std::string& path) const {
  if (!impl_) throw std::logic_error("Recognizer::Save: untrained");
  // The temporary keeps the extensions, which select the format (and .gz compression).
  AtomicFile file(path);
  {
    cv::FileStorage fs(file.temp_path(), cv::FileStorage::WRITE);
    if (!fs.isOpened()) throw std::runtime_error("cannot write " + path);
    fs << "provenance" << impl_->provenance;
    fs << "labels" << impl_->labels;
    fs << "training_homes" << impl_->training_homes;
    fs << "normal_radius_m" << impl_->features.normal_radius_m;
    fs << "voxel_m" << impl_->features.voxel_m;
    fs << "crop_px" << impl_->features.crop_px;
    fs << "extent_weight" << impl_->features.extent_weight;
    fs << "vfh" << impl_->vfh;
    fs << "log_extent" << impl_->log_extent;
    fs << "view_label" << impl_->view_label;
    fs << "vfh_scale" << impl_->vfh_scale;
    fs << "extent_scale" << impl_->extent_scale;
    fs << "forest"
       << "{";
    impl_->forest->write(fs);
    fs << "}";
    fs << "shape_forest"
       << "{";
    impl_->shape_forest->write(fs);
    fs << "}";
  }
  file.Commit();
}

Recognizer Recognizer::Load(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error("no recognizer at " + path +
                             ": train one with `seekbench train recognizer --out " + path + "`");
  }
  auto impl = std::make_shared<Impl>();
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) throw std::runtime_error("cannot open");
    fs["provenance"] >> impl->provenance;
    fs["labels"] >> impl->labels;
    if (!fs["training_homes"].empty()) fs["training_homes"] >> impl->training_homes;
    fs["normal_radius_m"] >> impl->features.normal_radius_m;
    fs["voxel_m"] >> impl->features.voxel_m;
    fs["crop_px"] >> impl->features.crop_px;
    if (!fs["extent_weight"].empty()) fs["extent_weight"] >> impl->features.extent_weight;
    fs["vfh"] >> impl->vfh;
    fs["log_extent"] >> impl->log_extent;
    fs["view_label"] >> impl->view_label;
    fs["vfh_scale"] >> impl->vfh_scale;
    fs["extent_scale"] >> impl->extent_scale;
    impl->forest = cv::ml::RTrees::create();
    impl->forest->read(fs["forest"]);
    impl->shape_forest = cv::ml::RTrees::create();
    impl->shape_forest->read(fs["shape_forest"]);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": malformed recognizer file (" + e.what() + ")");
  }
  if (impl->labels.empty() || impl->vfh.cols != kVfhBins || impl->vfh.type() != CV_32F ||
      impl->log_extent.rows != impl->vfh.rows ||
      static_cast<int>(impl->view_label.size()) != impl->vfh.rows || !impl->forest->isTrained() ||
      !impl->shape_forest->isTrained()) {
    throw std::runtime_error(path +
                             ": malformed recognizer file (keys provenance, labels, vfh, "
                             "log_extent, view_label, forest, shape_forest expected)");
  }
  impl->BuildIndex();
  Recognizer r;
  r.impl_ = std::move(impl);
  return r;
}

Recognition Recognizer::Recognize(const ObjectFeatures& f, const RecognizerParams& p) const {
  if (!impl_) throw std::logic_error("Recognizer::Recognize: untrained");
  p.Validate();
  const Impl& m = *impl_;
  const int L = static_cast<int>(m.labels.size());
  std::vector<double> log_p(L, 0.0);
  Recognition r;
  const bool geometry = static_cast<int>(f.vfh.size()) == kVfhBins && p.geometry_weight > 0;
  const bool appearance =
      static_cast<int>(f.appearance.size()) == m.appearance_length && p.appearance_weight > 0;
  if (!geometry && !appearance) {
    r.label = kUnknownLabel;
    return r;
  }
  const Eigen::Vector3f le = LogExtent(f.extent_m);
  if (geometry) {
    // The kd-tree: unknown when far from every view; the geometric cue itself without a crop.
    const int k = std::min(p.neighbours, m.vfh.rows);
    std::vector<float> query = m.Descriptor(f.vfh.data(), le.data());
    flann::Matrix<float> q(query.data(), 1, kVfhBins + 3);
    std::vector<int> idx(k);
    std::vector<float> dist(k);
    flann::Matrix<int> qi(idx.data(), 1, k);
    flann::Matrix<float> qd(dist.data(), 1, k);
    m.index->knnSearch(q, qi, qd, k, flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
    std::vector<double> best(L, std::numeric_limits<double>::infinity());
    for (int j = 0; j < k; ++j) {
      const int v = idx[j];
      if (v < 0) continue;
      best[m.view_label[v]] = std::min<double>(best[m.view_label[v]], std::sqrt(dist[j]));
    }
    const double dmin = *std::min_element(best.begin(), best.end());
    if (dmin > p.max_geometry_distance) {
      r.label = kUnknownLabel;
      return r;
    }
    int gbest = 0;
    if (static_cast<int>(f.appearance.size()) == m.appearance_length) {
      r.geometry_score = ForestScores(*m.shape_forest, GeometryRow(le, f.vfh, f.appearance), L,
                                      p.geometry_weight, &gbest);
    } else {
      // Labels without a neighbour count as one temperature beyond the worst neighbour.
      double dmax = dmin;
      for (double d : best)
        if (std::isfinite(d)) dmax = std::max(dmax, d);
      r.geometry_score.resize(L);
      for (int l = 0; l < L; ++l) {
        const double d = std::isfinite(best[l]) ? best[l] : dmax + p.geometry_temperature;
        r.geometry_score[l] =
            static_cast<float>(p.geometry_weight * (-(d - dmin) / p.geometry_temperature));
        if (best[l] < best[gbest]) gbest = l;
      }
    }
    for (int l = 0; l < L; ++l) log_p[l] += calibration_.geometry * r.geometry_score[l];
    r.geometry_label = m.labels[gbest];
  }
  if (appearance) {
    int abest = 0;
    r.appearance_score =
        ForestScores(*m.forest, AppearanceRow(le, f.appearance), L, p.appearance_weight, &abest);
    for (int l = 0; l < L; ++l) log_p[l] += calibration_.appearance * r.appearance_score[l];
    r.appearance_label = m.labels[abest];
  }
  const double top = *std::max_element(log_p.begin(), log_p.end());
  std::vector<double> post(L);
  double z = 0;
  for (int l = 0; l < L; ++l) z += post[l] = std::exp(log_p[l] - top);
  std::vector<int> order(L);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return post[a] > post[b]; });
  for (int i = 0; i < std::min(p.top_k, L); ++i)
    r.top_k.emplace_back(m.labels[order[i]], post[order[i]] / z);
  r.label = r.top_k.front().first;
  r.confidence = r.top_k.front().second;
  return r;
}

}  // namespace seekbench::perception
