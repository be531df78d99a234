#pragma once
/// Per-policy statistics over scored query rows: rates with Wilson score intervals and means.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "eval/store/result.h"

namespace seekbench::eval {

/// A closed interval [lo, hi].
struct Interval {
  double lo;
  double hi;
};

/// Wilson score interval for a binomial proportion `successes` / `n`, clamped to [0, 1].
/// Returns {0, 1} when n == 0 (no information). The default z gives a two-sided 95% interval.
/// @throws std::invalid_argument unless 0 <= successes <= n and z is finite and > 0.
Interval WilsonInterval(int successes, int n, double z = 1.959963984540054);

/// What one policy achieved over a set of query rows.
struct PolicySummary {
  std::string policy;
  int episodes{0};           // number of query rows
  int successes{0};          // rows with status "success"
  double success_rate{0.0};  // successes / episodes; 0 when episodes == 0
  Interval success_rate_ci95{0.0, 1.0};
  double p_first_correct{0.0};  // share of rows whose first container held the target
  Interval p_first_correct_ci95{0.0, 1.0};
  /// Mean over the rows that reached the right container (those with time_to_container_s);
  /// nullopt if none did.
  std::optional<double> mean_time_to_container_s;
  std::optional<Interval> mean_time_to_container_ci95;  // seeded percentile bootstrap
  int time_samples{0};                                  // rows that have time_to_container_s
  std::optional<double> median_time_to_container_s;
  std::optional<Interval> median_time_to_container_ci95;  // seeded percentile bootstrap
  std::optional<double> mean_path_length_m;  // over all rows; nullopt when episodes == 0
  std::optional<Interval> mean_path_length_ci95;
  std::optional<double> mean_spl;  // over rows with an SPL (target reachable)
  std::optional<Interval> mean_spl_ci95;
  double collisions_per_query{0.0};
  std::optional<Interval> collisions_per_query_ci95;
  std::optional<double> mean_localization_error_m;
  std::optional<Interval> mean_localization_error_ci95;
  double replans_per_query{0.0};
  std::optional<Interval> replans_per_query_ci95;
};

/// Percentile bootstrap interval (95%) of the mean of `values`: `resamples` resamples drawn
/// with a fixed seed, so the same values give the same interval. {v, v} for one value.
/// @throws std::invalid_argument for no values.
Interval BootstrapMeanInterval(const std::vector<double>& values, int resamples = 2000,
                               std::uint64_t seed = 20261215);
/// The same for the median (the mean of the two middle values for an even count).
Interval BootstrapMedianInterval(const std::vector<double>& values, int resamples = 2000,
                                 std::uint64_t seed = 20261215);
/// The median of `values`. @throws std::invalid_argument for no values.
double Median(std::vector<double> values);

/// One summary per policy in `policy_order` (in that order; a policy with no rows gets
/// episodes == 0), then one per other policy present in `rows`, sorted by name.
/// @throws std::invalid_argument if `policy_order` names a policy twice.
std::vector<PolicySummary> Summarize(const std::vector<ResultRow>& rows,
                                     const std::vector<std::string>& policy_order);

}  // namespace seekbench::eval
