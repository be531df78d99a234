#include "perception/calibration.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "core/atomic_file.h"

namespace seekbench::perception {
namespace {

constexpr double kMinScale = 0.01, kMaxScale = 100.0;

float At(const std::vector<float>& v, std::size_t l) { return l < v.size() ? v[l] : 0.0f; }

std::size_t Labels(const std::vector<float>& g, const std::vector<float>& a) {
  return std::max(g.size(), a.size());
}

// Per label, c_g x geometry + c_a x appearance, and the log of their exponentials' sum.
std::vector<double> Scores(const std::vector<float>& geometry, const std::vector<float>& appearance,
                           double c_g, double c_a, double* log_z) {
  const std::size_t L = Labels(geometry, appearance);
  std::vector<double> score(L);
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < L; ++l) {
    score[l] = c_g * At(geometry, l) + c_a * At(appearance, l);
    top = std::max(top, score[l]);
  }
  double z = 0;
  for (double x : score) z += std::exp(x - top);
  *log_z = top + std::log(z);
  return score;
}

// One sample's negative log-likelihood, and its gradient and Hessian in (c_g, c_a).
double SampleNll(const CalibrationSample& s, const Eigen::Vector2d& c, Eigen::Vector2d* grad,
                 Eigen::Matrix2d* hess) {
  double log_z = 0;
  const std::vector<double> score = Scores(s.geometry, s.appearance, c[0], c[1], &log_z);
  const std::size_t L = score.size();
  const std::size_t y = static_cast<std::size_t>(s.label);
  if (grad) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
    for (std::size_t l = 0; l < L; ++l) {
      const double p = std::exp(score[l] - log_z);
      const Eigen::Vector2d x(At(s.geometry, l), At(s.appearance, l));
      mean += p * x;
      second += p * x * x.transpose();
    }
    *grad += mean - Eigen::Vector2d(At(s.geometry, y), At(s.appearance, y));
    *hess += second - mean * mean.transpose();
  }
  return log_z - score[y];
}

double MeanNll(const std::vector<CalibrationSample>& samples, const Eigen::Vector2d& c,
               Eigen::Vector2d* grad = nullptr, Eigen::Matrix2d* hess = nullptr) {
  if (grad) grad->setZero();
  if (hess) hess->setZero();
  double sum = 0;
  for (const auto& s : samples) sum += SampleNll(s, c, grad, hess);
  const double n = static_cast<double>(samples.size());
  if (grad) *grad /= n;
  if (hess) *hess /= n;
  return sum / n;
}

Eigen::Vector2d Clamp(Eigen::Vector2d c) { return c.cwiseMax(kMinScale).cwiseMin(kMaxScale); }

}  // namespace

std::vector<double> CalibratedPosterior(const std::vector<float>& geometry,
                                        const std::vector<float>& appearance,
                                        const RecognizerCalibration& c) {
  double log_z = 0;
  std::vector<double> p = Scores(geometry, appearance, c.geometry, c.appearance, &log_z);
  for (double& x : p) x = std::exp(x - log_z);
  return p;
}

std::vector<std::pair<double, bool>> TopOne(const std::vector<CalibrationSample>& samples,
                                            const RecognizerCalibration& c) {
  std::vector<std::pair<double, bool>> out;
  out.reserve(samples.size());
  for (const auto& s : samples) {
    const std::vector<double> p = CalibratedPosterior(s.geometry, s.appearance, c);
    if (p.empty()) continue;
    const auto best = std::max_element(p.begin(), p.end());
    out.emplace_back(*best, best - p.begin() == s.label);
  }
  return out;
}

CalibrationFit FitCalibration(const std::vector<CalibrationSample>& samples_in) {
  std::vector<CalibrationSample> samples;
  for (const auto& s : samples_in) {
    if (s.label >= 0 && static_cast<std::size_t>(s.label) < Labels(s.geometry, s.appearance))
      samples.push_back(s);
  }
  if (samples.empty()) throw std::invalid_argument("FitCalibration: no sample with a known label");
  CalibrationFit fit;
  fit.samples = static_cast<int>(samples.size());
  Eigen::Vector2d c(1.0, 1.0);
  fit.nll_before = MeanNll(samples, c);
  double nll = fit.nll_before;
  for (int it = 0; it < 50; ++it) {
    Eigen::Vector2d g;
    Eigen::Matrix2d h;
    MeanNll(samples, c, &g, &h);
    h += 1e-9 * Eigen::Matrix2d::Identity();
    Eigen::Vector2d step = -h.ldlt().solve(g);
    if (!step.allFinite()) step = -g;
    // Backtracking on the projected step: the likelihood is convex, so a decrease exists.
    double t = 1.0, next = nll;
    Eigen::Vector2d candidate = c;
    for (int k = 0; k < 30; ++k, t *= 0.5) {
      candidate = Clamp(c + t * step);
      next = MeanNll(samples, candidate);
      if (next < nll) break;
    }
    fit.iterations = it + 1;
    if (!(next < nll)) break;
    const double gain = nll - next;
    c = candidate;
    nll = next;
    if (gain < 1e-10) break;
  }
  fit.calibration.geometry = c[0];
  fit.calibration.appearance = c[1];
  fit.nll_after = nll;
  return fit;
}

std::vector<ReliabilityBin> Reliability(const std::vector<std::pair<double, bool>>& top1,
                                        int bins) {
  std::vector<ReliabilityBin> out(std::max(1, bins));
  const int n = static_cast<int>(out.size());
  for (int b = 0; b < n; ++b) {
    out[b].lower = static_cast<double>(b) / n;
    out[b].upper = static_cast<double>(b + 1) / n;
  }
  for (const auto& [p, correct] : top1) {
    const int b = std::clamp(static_cast<int>(p * n), 0, n - 1);
    ++out[b].count;
    out[b].mean_confidence += p;
    out[b].accuracy += correct ? 1.0 : 0.0;
  }
  for (auto& b : out) {
    if (b.count == 0) continue;
    b.mean_confidence /= b.count;
    b.accuracy /= b.count;
  }
  return out;
}

double ExpectedCalibrationError(const std::vector<std::pair<double, bool>>& top1, int bins) {
  if (top1.empty()) return std::nan("");
  double e = 0;
  for (const auto& b : Reliability(top1, bins))
    e += b.count * std::abs(b.accuracy - b.mean_confidence);
  return e / static_cast<double>(top1.size());
}

void SaveCalibration(const CalibrationRecord& r, const std::string& path) {
  AtomicFile file(path);
  {
    cv::FileStorage fs(file.temp_path(), cv::FileStorage::WRITE);
    if (!fs.isOpened()) throw std::runtime_error("cannot write " + path);
    fs << "recognizer_provenance" << r.recognizer_provenance;
    fs << "provenance" << r.provenance;
    fs << "geometry_scale" << r.calibration.geometry;
    fs << "appearance_scale" << r.calibration.appearance;
    fs << "samples" << r.samples;
    fs << "nll_before" << r.nll_before << "nll_after" << r.nll_after;
    fs << "ece_before" << r.ece_before << "ece_after" << r.ece_after;
    fs << "verify_accept" << r.calibration.verification.accept;
    fs << "verify_reject" << r.calibration.verification.reject;
    fs << "verify_associate_m" << r.calibration.verification.associate_m;
    fs << "verify_eliminate" << r.calibration.verification.eliminate;
    fs << "verify_precision_target" << r.verify_precision_target;
    fs << "verify_miss_rate_target" << r.verify_miss_rate_target;
    fs << "verify_decisions" << r.verify_decisions;
    fs << "verify_precision" << r.verify_precision << "verify_recall" << r.verify_recall;
  }
  file.Commit();
}

CalibrationRecord LoadCalibration(const std::string& path) {
  CalibrationRecord r;
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": malformed calibration file (" + e.what() + ")");
  }
  if (!fs.isOpened()) throw std::runtime_error("cannot read calibration " + path);
  auto need = [&](const char* key) {
    const cv::FileNode n = fs[key];
    if (n.empty())
      throw std::runtime_error(path + ": malformed calibration file: key '" + key + "' missing");
    return n;
  };
  need("recognizer_provenance") >> r.recognizer_provenance;
  need("provenance") >> r.provenance;
  need("geometry_scale") >> r.calibration.geometry;
  need("appearance_scale") >> r.calibration.appearance;
  need("samples") >> r.samples;
  need("nll_before") >> r.nll_before;
  need("nll_after") >> r.nll_after;
  need("ece_before") >> r.ece_before;
  need("ece_after") >> r.ece_after;
  need("verify_accept") >> r.calibration.verification.accept;
  need("verify_reject") >> r.calibration.verification.reject;
  need("verify_associate_m") >> r.calibration.verification.associate_m;
  need("verify_eliminate") >> r.calibration.verification.eliminate;
  need("verify_precision_target") >> r.verify_precision_target;
  need("verify_miss_rate_target") >> r.verify_miss_rate_target;
  need("verify_decisions") >> r.verify_decisions;
  need("verify_precision") >> r.verify_precision;
  need("verify_recall") >> r.verify_recall;
  const VerificationThresholds& v = r.calibration.verification;
  if (!(v.accept > 0 && v.accept <= 1 && v.reject >= 0 && v.reject < v.accept && v.associate_m > 0))
    throw std::runtime_error(
        path +
        ": verification thresholds must satisfy 0 <= verify_reject < "
        "verify_accept <= 1, verify_associate_m > 0, 0 < verify_eliminate <= 1");
  for (double c : {r.calibration.geometry, r.calibration.appearance}) {
    if (!(c >= kMinScale && c <= kMaxScale))
      throw std::runtime_error(path + ": calibration temperatures must lie in [0.01, 100]");
  }
  return r;
}

}  // namespace seekbench::perception
