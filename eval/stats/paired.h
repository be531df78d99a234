#pragma once
/// Paired comparisons between policies on common seeds: the same homes, start poses and
/// queries, so the per-query difference removes what the seed decides.

#include <optional>
#include <string>
#include <vector>

#include "eval/stats/stats.h"
#include "eval/store/result.h"

namespace seekbench::eval {

/// What a paired comparison measures per query.
enum class PairedMetric {
  kTimeToContainer,  // sim seconds to the right container; pairs where both reached it
  kFirstCorrect,     // 1 if the first container held the target, else 0
  kSuccess,          // 1 on success, else 0
};
const char* PairedMetricName(PairedMetric metric);

/// `a` minus `b` over the queries both ran: same variant, seed and query index.
struct PairedComparison {
  std::string a, b;
  PairedMetric metric{PairedMetric::kTimeToContainer};
  int pairs{0};
  double mean_difference{0.0};  // mean of a - b over the pairs
  Interval ci95{0.0, 0.0};      // seeded percentile bootstrap of that mean
  double sd_difference{0.0};    // sample standard deviation of the differences
  /// Two-sided p-value of "no difference": a paired sign-flip permutation test (exact for up
  /// to 20 nonzero differences, else 20,000 seeded random flips).
  double p_value{1.0};
  /// Seeds needed to detect a true difference of the observed size with 80% power at
  /// two-sided alpha 0.05 (normal approximation, at this suite's pairs per seed); nullopt
  /// when the observed difference is 0.
  std::optional<long long> seeds_needed;
  int seeds{0};  // distinct (variant, seed) among the pairs
};

/// @throws std::invalid_argument if a == b.
PairedComparison ComparePaired(const std::vector<ResultRow>& rows, const std::string& a,
                               const std::string& b, PairedMetric metric);

/// The sign-flip test on `differences` (exact when at most `exact_limit` are nonzero).
double SignFlipPValue(const std::vector<double>& differences, int exact_limit = 20,
                      int resamples = 20000);

/// Every policy against `ground_truth` (time regret) and every other pair of policies, for
/// the metrics that have pairs; the policies in `policy_order` first.
std::vector<PairedComparison> CompareAll(const std::vector<ResultRow>& rows,
                                         const std::vector<std::string>& policy_order);

}  // namespace seekbench::eval
