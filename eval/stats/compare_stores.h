#pragma once
/// Two results folders of one suite, query by query: the same scenarios, seeds, policies and
/// queries run by two builds or two settings (a change, and main before it). Each policy's
/// success is compared on the queries both ran, paired (eval/stats/paired.h), with the queries
/// it gained and lost and each failure reason's count on either side.

#include <map>
#include <string>
#include <vector>

#include "eval/stats/paired.h"
#include "eval/store/result.h"

namespace seekbench::eval {

struct StoreComparison {
  std::string policy;
  PairedComparison success;  // b minus a over the paired queries (a and b: "a", "b")
  int successes_a{0}, successes_b{0};
  int gained{0}, lost{0};  // failed in a and succeeded in b; the other way
  /// Paired rows whose queries differ (another scenario under the same name): left out.
  int mismatched{0};
  std::map<std::string, std::pair<int, int>> failures;  // reason: count in a, in b (paired)
};

/// Per policy with queries in both, in `a`'s order of first appearance. Rows pair on scenario,
/// variant, seed, policy and query index.
std::vector<StoreComparison> CompareStores(const std::vector<ResultRow>& a,
                                           const std::vector<ResultRow>& b);

/// The comparison as text (a table per policy) and as one JSON object.
std::string FormatStoreComparison(const std::vector<StoreComparison>& c, const std::string& a,
                                  const std::string& b);
std::string StoreComparisonJson(const std::vector<StoreComparison>& c, const std::string& a,
                                const std::string& b);

}  // namespace seekbench::eval
