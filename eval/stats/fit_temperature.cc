#include "eval/stats/fit_temperature.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace seekbench::eval {

std::vector<std::optional<double>> ParseScores(const std::string& json) {
  auto fail = [&] { throw std::invalid_argument("malformed semantic_scores '" + json + "'"); };
  const nlohmann::json scores = nlohmann::json::parse(json, nullptr, false);
  if (!scores.is_array()) fail();
  std::vector<std::optional<double>> out;
  for (const auto& v : scores) {
    if (v.is_null()) {
      out.push_back(std::nullopt);
    } else if (v.is_number()) {
      out.push_back(v.get<double>());
    } else {
      fail();
    }
  }
  return out;
}

TemperatureFit FitTemperature(const std::vector<ResultRow>& rows) {
  struct Sample {
    std::vector<double> ss;
    int target{0};
  };
  std::vector<Sample> samples;
  TemperatureFit fit;
  for (const auto& r : rows) {
    if (r.semantic_scores.empty() || r.target_table < 0) {
      ++fit.skipped;
      continue;
    }
    const auto scores = ParseScores(r.semantic_scores);
    if (r.target_table >= static_cast<int>(scores.size()) || !scores[r.target_table]) {
      ++fit.skipped;
      continue;
    }
    Sample s;
    for (int k = 0; k < static_cast<int>(scores.size()); ++k) {
      if (!scores[k]) continue;
      if (k == r.target_table) s.target = static_cast<int>(s.ss.size());
      s.ss.push_back(*scores[k]);
    }
    samples.push_back(std::move(s));
  }
  if (samples.empty())
    throw std::invalid_argument("no row with semantic scores and a scored target table");
  auto mean_ll = [&](double t) {
    double sum = 0;
    for (const auto& s : samples) {
      const double top = *std::max_element(s.ss.begin(), s.ss.end());
      double z = 0;
      for (double v : s.ss) z += std::exp((v - top) / t);
      sum += (s.ss[s.target] - top) / t - std::log(z);
    }
    return sum / samples.size();
  };
  // The log-likelihood is unimodal in log T for these softmax models in practice; golden
  // section over a wide bracket, then the better end if the optimum sits on it.
  double a = std::log(1e-3), b = std::log(10.0);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  for (int it = 0; it < 100; ++it) {
    if (mean_ll(std::exp(c)) > mean_ll(std::exp(d)))
      b = d;
    else
      a = c;
    c = b - g * (b - a);
    d = a + g * (b - a);
  }
  fit.temperature = std::exp(0.5 * (a + b));
  fit.mean_log_likelihood = mean_ll(fit.temperature);
  fit.queries = static_cast<int>(samples.size());
  double uniform = 0, top1 = 0;
  for (const auto& s : samples) {
    uniform -= std::log(static_cast<double>(s.ss.size()));
    top1 += std::max_element(s.ss.begin(), s.ss.end()) - s.ss.begin() == s.target ? 1 : 0;
  }
  fit.uniform_log_likelihood = uniform / samples.size();
  fit.top1 = top1 / samples.size();
  return fit;
}

}  // namespace seekbench::eval
