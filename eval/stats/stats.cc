#include "eval/stats/stats.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/rng.h"

namespace seekbench::eval {
namespace {

// Running sums for one policy.
struct Tally {
  int rows{0};
  int successes{0};
  int first_correct{0};
  double time_sum_s{0.0};
  int time_samples{0};
  std::vector<double> times;
  std::vector<double> paths, spls, collisions, localization, replans;
};

double Mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

PolicySummary Finish(const std::string& policy, const Tally& tally) {
  PolicySummary summary;
  summary.policy = policy;
  summary.episodes = tally.rows;
  summary.successes = tally.successes;
  summary.success_rate_ci95 = WilsonInterval(tally.successes, tally.rows);
  summary.p_first_correct_ci95 = WilsonInterval(tally.first_correct, tally.rows);
  summary.time_samples = tally.time_samples;
  if (tally.rows > 0) {
    summary.success_rate = static_cast<double>(tally.successes) / tally.rows;
    summary.p_first_correct = static_cast<double>(tally.first_correct) / tally.rows;
    summary.mean_path_length_m = Mean(tally.paths);
    summary.mean_path_length_ci95 = BootstrapMeanInterval(tally.paths);
    summary.collisions_per_query = Mean(tally.collisions);
    summary.collisions_per_query_ci95 = BootstrapMeanInterval(tally.collisions);
    summary.replans_per_query = Mean(tally.replans);
    summary.replans_per_query_ci95 = BootstrapMeanInterval(tally.replans);
  }
  if (!tally.spls.empty()) {
    summary.mean_spl = Mean(tally.spls);
    summary.mean_spl_ci95 = BootstrapMeanInterval(tally.spls);
  }
  if (!tally.localization.empty()) {
    summary.mean_localization_error_m = Mean(tally.localization);
    summary.mean_localization_error_ci95 = BootstrapMeanInterval(tally.localization);
  }
  if (tally.time_samples > 0) {
    summary.mean_time_to_container_s = tally.time_sum_s / tally.time_samples;
    summary.mean_time_to_container_ci95 = BootstrapMeanInterval(tally.times);
    summary.median_time_to_container_s = Median(tally.times);
    summary.median_time_to_container_ci95 = BootstrapMedianInterval(tally.times);
  }
  return summary;
}

}  // namespace

namespace {

template <class Statistic>
Interval Bootstrap(const char* what, const std::vector<double>& values, int resamples,
                   std::uint64_t seed, Statistic statistic) {
  if (values.empty()) throw std::invalid_argument(std::string(what) + ": no values");
  if (resamples < 1) throw std::invalid_argument(std::string(what) + ": resamples < 1");
  Rng rng(seed);
  const int n = static_cast<int>(values.size());
  std::vector<double> stats(resamples), sample(n);
  for (int r = 0; r < resamples; ++r) {
    for (int i = 0; i < n; ++i) sample[i] = values[rng.UniformInt(0, n - 1)];
    stats[r] = statistic(sample);
  }
  std::sort(stats.begin(), stats.end());
  auto at = [&](double q) {
    return stats[std::clamp(static_cast<int>(std::floor(q * (resamples - 1) + 0.5)), 0,
                            resamples - 1)];
  };
  return {at(0.025), at(0.975)};
}

}  // namespace

double Median(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("Median: no values");
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + mid));
}

Interval BootstrapMeanInterval(const std::vector<double>& values, int resamples,
                               std::uint64_t seed) {
  return Bootstrap("BootstrapMeanInterval", values, resamples, seed, Mean);
}

Interval BootstrapMedianInterval(const std::vector<double>& values, int resamples,
                                 std::uint64_t seed) {
  return Bootstrap("BootstrapMedianInterval", values, resamples, seed,
                   [](const std::vector<double>& v) { return Median(v); });
}

Interval WilsonInterval(int successes, int n, double z) {
  if (n < 0 || successes < 0 || successes > n) {
    throw std::invalid_argument("WilsonInterval: need 0 <= successes <= n, got successes " +
                                std::to_string(successes) + ", n " + std::to_string(n));
  }
  if (!std::isfinite(z) || z <= 0.0) {
    throw std::invalid_argument("WilsonInterval: z must be finite and > 0, got " +
                                std::to_string(z));
  }
  if (n == 0) return {0.0, 1.0};
  const double nd = n;
  const double p = successes / nd;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / nd;
  const double center = (p + z2 / (2.0 * nd)) / denominator;
  const double half_width = z * std::sqrt(p * (1.0 - p) / nd + z2 / (4.0 * nd * nd)) / denominator;
  // The bounds are exact at p = 0 and p = 1; rounding must not move them.
  const double lo = successes == 0 ? 0.0 : std::max(0.0, center - half_width);
  const double hi = successes == n ? 1.0 : std::min(1.0, center + half_width);
  return {lo, hi};
}

std::vector<PolicySummary> Summarize(const std::vector<ResultRow>& rows,
                                     const std::vector<std::string>& policy_order) {
  std::set<std::string> ordered;
  for (const std::string& policy : policy_order) {
    if (!ordered.insert(policy).second) {
      throw std::invalid_argument("Summarize: policy '" + policy +
                                  "' appears twice in policy_order");
    }
  }

  std::map<std::string, Tally> tallies;  // Sorted by policy name.
  for (const ResultRow& row : rows) {
    Tally& tally = tallies[row.policy];
    if (row.status == RowStatus::kSuccess) ++tally.successes;
    ++tally.rows;
    if (row.first_correct) ++tally.first_correct;
    if (row.time_to_container_s.has_value()) {
      tally.time_sum_s += *row.time_to_container_s;
      tally.times.push_back(*row.time_to_container_s);
      ++tally.time_samples;
    }
    tally.paths.push_back(row.path_length_m);
    if (row.spl) tally.spls.push_back(*row.spl);
    tally.collisions.push_back(row.collisions);
    if (row.localization_error_m) tally.localization.push_back(*row.localization_error_m);
    tally.replans.push_back(row.replans);
  }

  std::vector<PolicySummary> summaries;
  summaries.reserve(policy_order.size() + tallies.size());
  for (const std::string& policy : policy_order) {
    const auto it = tallies.find(policy);
    summaries.push_back(Finish(policy, it != tallies.end() ? it->second : Tally{}));
  }
  for (const auto& [policy, tally] : tallies) {
    if (!ordered.contains(policy)) summaries.push_back(Finish(policy, tally));
  }
  return summaries;
}

}  // namespace seekbench::eval
