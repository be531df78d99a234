#include "perception/recognizer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seekbench::perception {

Recognition Recognize(const ObjectFeatures& measured, const ObjectModelDb& db,
                      const RecognizerParams& params) {
  if (db.models.empty()) throw std::invalid_argument("Recognize: empty object model database");
  std::vector<std::pair<std::string, double>> scores;  // (label, log-likelihood)
  std::vector<double> worst_sigma;                     // per model, the largest |r|
  for (const auto& m : db.models) {
    double ll = 0, worst = 0;
    for (int i = 0; i < 3; ++i) {
      const double mu = m.mean.extent_m[i];
      const double sigma = std::max(
          {m.stddev.extent_m[i], params.min_extent_sigma_m, params.relative_extent_sigma * mu});
      const double r = (measured.extent_m[i] - mu) / sigma;
      worst = std::max(worst, std::abs(r));
      ll += -0.5 * r * r - std::log(sigma);
    }
    if (m.samples.empty()) {
      for (int i = 0; i < 3; ++i) {
        const double sigma = std::max<double>(m.stddev.rgb[i], params.min_rgb_sigma);
        const double r = (measured.rgb[i] - m.mean.rgb[i]) / sigma;
        worst = std::max(worst, std::abs(r));
        ll += params.color_weight * (-0.5 * r * r - std::log(sigma));
      }
    } else {
      // Colour against the nearest training sample (kinds come in several colours), with a
      // fixed bandwidth.
      double best = -1e300, best_worst = 0;
      const double sigma = params.sample_rgb_sigma;
      for (const auto& s : m.samples) {
        double c = 0, w = 0;
        for (int i = 0; i < 3; ++i) {
          const double r = (measured.rgb[i] - s.rgb[i]) / sigma;
          c += -0.5 * r * r - std::log(sigma);
          w = std::max(w, std::abs(r));
        }
        if (c > best) {
          best = c;
          best_worst = w;
        }
      }
      worst = std::max(worst, best_worst);
      ll += params.color_weight * best;
    }
    scores.emplace_back(m.label, ll);
    worst_sigma.push_back(worst);
  }
  const auto best_it =
      std::max_element(scores.begin(), scores.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; });
  const bool unknown = worst_sigma[best_it - scores.begin()] > params.max_feature_sigma;
  std::stable_sort(scores.begin(), scores.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  const double best = scores.front().second;
  double z = 0;
  for (const auto& s : scores) z += std::exp(s.second - best);
  Recognition r;
  r.label = unknown ? kUnknownLabel : scores.front().first;
  r.log_likelihood = best;
  r.confidence = unknown ? 0.0 : 1.0 / z;
  const int k = std::min<int>(params.top_k, static_cast<int>(scores.size()));
  for (int i = 0; i < k; ++i) {
    r.top_k.emplace_back(scores[i].first, std::exp(scores[i].second - best) / z);
  }
  return r;
}

}  // namespace seekbench::perception
