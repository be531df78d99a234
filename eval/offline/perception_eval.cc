#include "eval/offline/perception_eval.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "core/atomic_file.h"
#include "eval/episode/episode.h"
#include "eval/episode/scene_to_map.h"
#include "eval/offline/staged_view.h"
#include "perception/cloud.h"
#include "planning/occupancy_grid.h"
#include "robots/shelly.h"
#include "sim/sensors.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace {

// Distance from a rectangle's centre to its edge along direction `dir` (unit, world frame).
double EdgeDistance(const scenes::Table& t, const Eigen::Vector2d& dir) {
  const double c = std::cos(t.pose.yaw_rad), s = std::sin(t.pose.yaw_rad);
  const double u = std::abs(c * dir.x() + s * dir.y()), v = std::abs(-s * dir.x() + c * dir.y());
  const double hl = 0.5 * t.length_m, hw = 0.5 * t.width_m;
  return std::min(u > 1e-9 ? hl / u : 1e9, v > 1e-9 ? hw / v : 1e9);
}

double Ratio(int a, int b) { return b > 0 ? static_cast<double>(a) / b : std::nan(""); }

}  // namespace

double PerceptionFigures::table_recall() const { return Ratio(tables_detected, tables_in_view); }
double PerceptionFigures::table_precision() const { return Ratio(detections_true, detections); }
double PerceptionFigures::segmentation_recall() const {
  return Ratio(objects_segmented, objects_visible);
}
double PerceptionFigures::segmentation_precision() const {
  return Ratio(clusters_matched, clusters);
}
double PerceptionFigures::mean_iou() const {
  return objects_visible ? iou_sum / objects_visible : std::nan("");
}
double PerceptionFigures::top1_accuracy() const { return Ratio(top1, recognized); }
double PerceptionFigures::top3_accuracy() const { return Ratio(top3, recognized); }
double PerceptionFigures::ece() const {
  return perception::ExpectedCalibrationError(top1_confidence);
}
double PerceptionFigures::raw_ece() const {
  return perception::ExpectedCalibrationError(raw_top1_confidence);
}

double Quantile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double x = p * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(x));
  const std::size_t j = std::min(v.size() - 1, i + 1);
  return v[i] + (x - i) * (v[j] - v[i]);
}

std::vector<PerceptionView> RenderPerceptionViews(const scenarios::Scenario& scenario,
                                                  const std::vector<long long>& seeds,
                                                  const PerceptionEvalParams& params,
                                                  const std::function<void(int, int)>& progress) {
  const robots::ShellyParams robot;
  std::vector<PerceptionView> views;
  int done = 0;
  for (long long seed : seeds) {
    const scenes::SceneSpec spec = EpisodeScene(scenario, seed);
    sim::World world(EpisodeMjcf(scenario, spec), robot);
    if (world.Settle(scenario.sim.settle_s) != sim::StepStatus::kOk) {
      throw std::runtime_error("seed " + std::to_string(seed) +
                               ": the scene diverged while settling: " + world.diverged_reason());
    }
    sim::HeadCamera camera(world, robot, sim::ParseGlBackend(scenario.sim.render_backend),
                           scenario.robot.camera.width, scenario.robot.camera.height,
                           NoiseFor(scenario.robot.camera));
    planning::GridParams gp;
    gp.robot_radius_m = robot.base_radius_m;
    const planning::OccupancyGrid grid(PriorMapFromScene(spec), gp);
    // Geom id -> object index, through the geom's body ("obj_<index>", scenes/mjcf_writer).
    const mjModel* m = world.model();
    std::unordered_map<std::string, int> object_of_body;
    for (int k = 0; k < static_cast<int>(spec.objects.size()); ++k)
      object_of_body["obj_" + std::to_string(k)] = k;
    std::vector<int> object_of_geom(m->ngeom, -1);
    for (int g = 0; g < m->ngeom; ++g) {
      const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
      if (!body) continue;
      const auto it = object_of_body.find(body);
      if (it != object_of_body.end()) object_of_geom[g] = it->second;
    }
    std::vector<PerceptionView::Object> objects;
    for (const auto& o : spec.objects) {
      objects.push_back({o.category, o.position_W + Eigen::Vector3d(0, 0, 0.5 * o.size_m.z()),
                         o.size_m, o.table});
    }
    std::vector<perception::TableRegion> all_tables;
    for (const auto& t : spec.tables) all_tables.push_back(RegionOf(t));
    Rng rng = Rng(static_cast<std::uint64_t>(seed)).Child("perception_eval");
    for (int ti = 0; ti < static_cast<int>(spec.tables.size()); ++ti) {
      const scenes::Table& t = spec.tables[ti];
      for (int v = 0; v < params.views_per_table; ++v) {
        // A free pose that sees the table: on a random bearing, at a random distance.
        std::optional<Pose2> pose;
        double distance = 0;
        for (int tries = 0; tries < 200 && !pose; ++tries) {
          const double bearing = rng.Uniform(-M_PI, M_PI);
          const Eigen::Vector2d dir(std::cos(bearing), std::sin(bearing));
          distance = rng.Uniform(params.min_distance_m, params.max_distance_m);
          const double edge = EdgeDistance(t, dir);
          const Eigen::Vector2d p = t.pose.position() + (edge + distance) * dir;
          if (!grid.InBounds(grid.ToCell(p)) || !grid.Comfortable(grid.ToCell(p))) continue;
          const Eigen::Vector2d near = t.pose.position() + (edge + robot.base_radius_m + 0.1) * dir;
          if (!grid.SegmentFree(p, near)) continue;
          pose = Pose2{p.x(), p.y(), std::atan2(-dir.y(), -dir.x())};
        }
        if (!pose) continue;
        PlaceAndAim(&world, robot, *pose, Eigen::Vector3d(t.pose.x_m, t.pose.y_m, t.height_m),
                    "seed " + std::to_string(seed));
        PerceptionView view;
        view.seed = seed;
        view.table = ti;
        view.distance_m = distance;
        Rng noise = rng.Child("noise" + std::to_string(ti) + "_" + std::to_string(v));
        view.frame = camera.Capture(world, &noise);
        view.X_WC = pose->ToIsometry() * view.frame.X_BC;
        view.region = all_tables[ti];
        view.all_tables = all_tables;
        const std::vector<std::int32_t> ids = camera.CaptureGeomIds(world);
        view.pixel_object.resize(ids.size());
        for (std::size_t i = 0; i < ids.size(); ++i)
          view.pixel_object[i] = ids[i] >= 0 ? object_of_geom[ids[i]] : -1;
        view.objects = objects;
        views.push_back(std::move(view));
      }
    }
    if (progress) progress(++done, static_cast<int>(seeds.size()));
  }
  return views;
}

ViewMatch MatchView(const PerceptionView& view, const perception::SegmentedView& sv,
                    int min_visible_points) {
  const auto& cloud = sv.cloud;
  const auto& clusters = sv.segmentation.objects;
  std::map<int, int> true_points;  // object -> points in the cloud
  std::vector<int> point_object(cloud.points.size(), -1);
  for (std::size_t i = 0; i < cloud.pixels.size(); ++i) {
    const int k = view.pixel_object[cloud.pixels[i]];
    if (k >= 0 && view.objects[k].table == view.table) {
      point_object[i] = k;
      ++true_points[k];
    }
  }
  // Points of each object in each cluster.
  std::vector<std::map<int, int>> overlap(clusters.size());
  for (std::size_t c = 0; c < clusters.size(); ++c)
    for (int i : clusters[c].point_indices)
      if (point_object[i] >= 0) ++overlap[c][point_object[i]];
  auto iou = [&](std::size_t c, int k) {
    const auto it = overlap[c].find(k);
    if (it == overlap[c].end()) return 0.0;
    const int uni = clusters[c].num_points + true_points[k] - it->second;
    return static_cast<double>(it->second) / uni;
  };
  ViewMatch out;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    double best = 0;
    int most = -1;  // the object with most of the cluster's points (the lowest index on a tie)
    for (const auto& [k, n] : overlap[c]) {
      best = std::max(best, iou(c, k));
      if (most < 0 || n > overlap[c][most]) most = k;
    }
    out.cluster_iou.push_back(best);
    out.cluster_owner.push_back(most >= 0 && 2 * overlap[c][most] >= clusters[c].num_points ? most
                                                                                            : -1);
  }
  for (const auto& [k, n] : true_points) {
    if (n < min_visible_points) continue;
    ViewMatch::Object m{k, -1, 0.0};
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      const double x = iou(c, k);
      if (x > m.iou) m.iou = x, m.cluster = static_cast<int>(c);
    }
    out.objects.push_back(m);
  }
  return out;
}

PerceptionEvaluation EvaluatePerception(const std::vector<PerceptionView>& views,
                                        const perception::Recognizer& recognizer,
                                        const PerceptionEvalParams& params) {
  using Clock = std::chrono::steady_clock;
  PerceptionEvaluation out;
  const std::vector<std::string>& labels = recognizer.labels();  // sorted
  auto LabelIndex = [&](const std::string& category) { return recognizer.LabelIndex(category); };
  for (const PerceptionView& view : views) {
    PerceptionFigures* figs[2] = {&out.all,
                                  view.distance_m <= params.near_distance_m ? &out.near : nullptr};
    auto each = [&](auto&& f) {
      for (PerceptionFigures* g : figs)
        if (g) f(*g);
    };
    each([](PerceptionFigures& g) { ++g.views; });
    // The pipeline the agent runs, timed.
    const auto t0 = Clock::now();
    const perception::SegmentedView sv =
        perception::SegmentView(view.frame, view.X_WC, view.region, params.inspect);
    std::vector<perception::Recognition> rec;
    for (const auto& o : sv.segmentation.objects) {
      rec.push_back(recognizer.Recognize(
          perception::ComputeFeatures(sv.cloud, o, view.X_WC.translation(), view.frame.rgb,
                                      recognizer.feature_params()),
          params.inspect.recognizer));
    }
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    each([&](PerceptionFigures& g) { g.pipeline_ms.push_back(ms); });

    // Tables over the full frame.
    const PointCloud full = perception::DepthToCloud(view.frame, view.X_WC, 2);
    const auto detected = perception::DetectTables(full, params.tables);
    std::optional<double> height_error;
    int truly = 0;
    for (const auto& d : detected) {
      const int k = perception::AssociateTable(d, view.all_tables, 0.2, 0.05);
      truly += k >= 0;
      if (k == view.table) {
        const double e = std::abs(d.height_m - view.region.height_m);
        height_error = std::min(height_error.value_or(e), e);
      }
    }
    const bool in_view = sv.attention.contour_fraction >= 0.5;
    each([&](PerceptionFigures& g) {
      g.detections += static_cast<int>(detected.size());
      g.detections_true += truly;
      if (in_view) {
        ++g.tables_in_view;
        if (height_error) {
          ++g.tables_detected;
          g.table_height_error_m.push_back(*height_error);
        }
      }
    });

    // Segmentation against the true points of each object on the viewed table.
    const ViewMatch match = MatchView(view, sv, params.min_visible_points);
    const auto& clusters = sv.segmentation.objects;
    int matched_clusters = 0;
    ClusterView cv;
    cv.seed = view.seed;
    cv.table = view.table;
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      matched_clusters += match.cluster_iou[c] >= params.match_iou;
      const int owner = match.cluster_owner[c];
      cv.centroids_W.push_back(clusters[c].centroid_W);
      cv.clusters.push_back({rec[c].geometry_score, rec[c].appearance_score,
                             owner >= 0 ? LabelIndex(view.objects[owner].category) : -1});
    }
    if (figs[1]) {
      for (const auto& o : view.objects) {
        const int l = LabelIndex(o.category);
        if (l >= 0 &&
            std::find(cv.home_labels.begin(), cv.home_labels.end(), l) == cv.home_labels.end())
          cv.home_labels.push_back(l);
      }
      out.near_views.push_back(std::move(cv));
    }
    each([&](PerceptionFigures& g) {
      g.clusters += static_cast<int>(clusters.size());
      g.clusters_matched += matched_clusters;
    });
    for (const ViewMatch::Object& m : match.objects) {
      const bool segmented = m.iou >= params.match_iou;
      const auto& obj = view.objects[m.object];
      each([&](PerceptionFigures& g) {
        ++g.objects_visible;
        g.iou_sum += m.iou;
        if (!segmented) return;
        ++g.objects_segmented;
        const perception::Recognition& r = rec[m.cluster];
        ++g.recognized;
        g.top1 += r.label == obj.category;
        bool in3 = false;
        for (const auto& [label, p] : r.top_k) in3 = in3 || label == obj.category;
        g.top3 += in3;
        ++g.confusion[{obj.category, r.label}];
        g.top1_confidence.emplace_back(r.confidence, r.label == obj.category);
        if (!r.geometry_score.empty() || !r.appearance_score.empty()) {
          const std::vector<double> p =
              perception::CalibratedPosterior(r.geometry_score, r.appearance_score, {});
          const int top = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
          g.raw_top1_confidence.emplace_back(p[top], labels[top] == obj.category);
          if (const int l = LabelIndex(obj.category); l >= 0)
            g.samples.push_back({r.geometry_score, r.appearance_score, l});
        } else {
          g.raw_top1_confidence.emplace_back(0.0, false);
        }
        g.position_error_m.push_back((clusters[m.cluster].centroid_W - obj.centre_W).norm());
      });
    }
  }
  return out;
}

std::vector<perception::VisitSample> VisitSamples(const std::vector<ClusterView>& views,
                                                  const perception::RecognizerCalibration& c) {
  std::map<std::pair<long long, int>, perception::VisitSample> visits;  // by (seed, table)
  for (const ClusterView& v : views) {
    perception::VisitSample& s = visits[{v.seed, v.table}];
    s.home = v.seed;
    s.targets = v.home_labels;
    std::vector<perception::ClusterEvidence> evidence(v.clusters.size());
    std::vector<int> truth(v.clusters.size());
    for (std::size_t i = 0; i < v.clusters.size(); ++i) {
      const perception::CalibrationSample& k = v.clusters[i];
      evidence[i].centroid_W = v.centroids_W[i];
      if (!k.geometry.empty() || !k.appearance.empty())
        evidence[i].posterior = perception::CalibratedPosterior(k.geometry, k.appearance, c);
      truth[i] = k.label;
    }
    s.views.push_back(std::move(evidence));
    s.truth.push_back(std::move(truth));
  }
  std::vector<perception::VisitSample> out;
  for (auto& [key, s] : visits) out.push_back(std::move(s));
  return out;
}

void WriteConfusionPng(const PerceptionFigures& f, const std::vector<std::string>& labels_in,
                       const std::string& path) {
  std::vector<std::string> labels = labels_in;
  for (const auto& [key, n] : f.confusion) {
    for (const std::string& l : {key.first, key.second})
      if (std::find(labels.begin(), labels.end(), l) == labels.end()) labels.push_back(l);
  }
  const int n = static_cast<int>(labels.size());
  if (n == 0) throw std::invalid_argument("confusion matrix: no labels");
  std::unordered_map<std::string, int> index;
  for (int i = 0; i < n; ++i) index[labels[i]] = i;
  cv::Mat counts = cv::Mat::zeros(n, n, CV_32F);
  for (const auto& [key, c] : f.confusion)
    counts.at<float>(index[key.first], index[key.second]) += static_cast<float>(c);
  // Row-normalized: each true label's distribution over predictions.
  cv::Mat norm = cv::Mat::zeros(n, n, CV_8U);
  for (int i = 0; i < n; ++i) {
    const double sum = cv::sum(counts.row(i))[0];
    if (sum <= 0) continue;
    for (int j = 0; j < n; ++j)
      norm.at<std::uint8_t>(i, j) = static_cast<std::uint8_t>(255 * counts.at<float>(i, j) / sum);
  }
  const int cell = 12, margin = 130;
  cv::Mat big;
  cv::resize(norm, big, cv::Size(n * cell, n * cell), 0, 0, cv::INTER_NEAREST);
  cv::Mat colored;
  cv::applyColorMap(big, colored, cv::COLORMAP_VIRIDIS);
  cv::Mat canvas(margin + n * cell + 10, margin + n * cell + 10, CV_8UC3,
                 cv::Scalar(255, 255, 255));
  colored.copyTo(canvas(cv::Rect(margin, margin, n * cell, n * cell)));
  for (int i = 0; i < n; ++i) {
    cv::putText(canvas, labels[i], cv::Point(4, margin + i * cell + cell - 3),
                cv::FONT_HERSHEY_PLAIN, 0.7, cv::Scalar(0, 0, 0));
  }
  // Column labels, written on a rotated strip.
  cv::Mat strip(cell * n, margin, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int j = 0; j < n; ++j) {
    cv::putText(strip, labels[j], cv::Point(4, j * cell + cell - 3), cv::FONT_HERSHEY_PLAIN, 0.7,
                cv::Scalar(0, 0, 0));
  }
  cv::Mat rotated;
  cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  rotated.copyTo(canvas(cv::Rect(margin, 0, n * cell, margin)));
  cv::putText(canvas, "true (rows) x predicted (columns)", cv::Point(4, 14), cv::FONT_HERSHEY_PLAIN,
              0.9, cv::Scalar(0, 0, 0));
  AtomicFile file(path);
  if (!cv::imwrite(file.temp_path(), canvas)) throw std::runtime_error("cannot write " + path);
  file.Commit();
}

}  // namespace seekbench::eval

namespace seekbench::eval {

namespace {

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

}  // namespace

void WriteReliabilityPng(const PerceptionFigures& f, const std::string& title,
                         const std::string& path) {
  const int bins = 15, size = 360, left = 50, top = 40, bottom = 50;
  cv::Mat canvas(top + size + bottom, left + size + 90, CV_8UC3, cv::Scalar(255, 255, 255));
  auto at = [&](double confidence, double accuracy) {
    return cv::Point(left + static_cast<int>(std::lround(confidence * size)),
                     top + size - static_cast<int>(std::lround(accuracy * size)));
  };
  const cv::Scalar grey(200, 200, 200), black(0, 0, 0), bar(180, 120, 40), raw(40, 40, 220);
  for (int i = 0; i <= 10; ++i) {
    cv::line(canvas, at(i / 10.0, 0), at(i / 10.0, 1), grey);
    cv::line(canvas, at(0, i / 10.0), at(1, i / 10.0), grey);
    if (i % 2 == 0) {
      const std::string t = Fixed(i / 10.0, 1);
      cv::putText(canvas, t, at(i / 10.0, 0) + cv::Point(-10, 16), cv::FONT_HERSHEY_PLAIN, 0.9,
                  black);
      cv::putText(canvas, t, at(0, i / 10.0) + cv::Point(-32, 5), cv::FONT_HERSHEY_PLAIN, 0.9,
                  black);
    }
  }
  const auto calibrated = perception::Reliability(f.top1_confidence, bins);
  for (const auto& b : calibrated) {
    if (b.count == 0) continue;
    cv::rectangle(canvas, at(b.lower, b.accuracy) + cv::Point(1, 0),
                  at(b.upper, 0) - cv::Point(1, 0), bar, cv::FILLED);
  }
  cv::line(canvas, at(0, 0), at(1, 1), black, 1, cv::LINE_AA);
  for (const auto& b : perception::Reliability(f.raw_top1_confidence, bins)) {
    if (b.count > 0) cv::circle(canvas, at(b.mean_confidence, b.accuracy), 4, raw, cv::FILLED);
  }
  cv::rectangle(canvas, at(0, 1), at(1, 0), black);
  cv::putText(canvas, title, cv::Point(8, 16), cv::FONT_HERSHEY_PLAIN, 1.0, black);
  cv::putText(
      canvas,
      "bars: calibrated, ECE " + Fixed(f.ece(), 3) + "; dots: raw, ECE " + Fixed(f.raw_ece(), 3),
      cv::Point(8, 32), cv::FONT_HERSHEY_PLAIN, 0.9, black);
  cv::putText(
      canvas,
      "top-1 confidence (x) vs accuracy (y), n = " + std::to_string(f.top1_confidence.size()),
      cv::Point(8, top + size + 38), cv::FONT_HERSHEY_PLAIN, 0.9, black);
  AtomicFile file(path);
  if (!cv::imwrite(file.temp_path(), canvas)) throw std::runtime_error("cannot write " + path);
  file.Commit();
}

}  // namespace seekbench::eval
