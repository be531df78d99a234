#pragma once
/// Search policies: which container to inspect next. The executive re-asks after every miss,
/// so a policy can use what it just learned. Built by one explicit factory from a name:
/// random; tsp (the shortest tour over what is left); frontier (the nearest: with a map that
/// lacks its containers, Yamauchi's frontier exploration); the informed ones, from what the
/// robot's PLSA learned (thesis ch. 4): plsa (tables by descending semantic similarity, the
/// thesis' oracle), plsa_direct (the direct-match baseline of ch. 4 Table 2) and
/// expected_time (the order minimizing the expected time to reach the object's table);
/// ground_truth (privileged).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "planning/prior_map.h"
#include "planning/privileged.h"

namespace seekbench::planning {

struct SearchContext {
  const PriorMap* map{nullptr};
  std::string query;
  Pose2 robot;                 // the agent's estimate
  std::vector<int> unvisited;  // table indices, never empty when a policy is asked
  /// Path length (m) from the robot to table i's approach pose; infinity if unreachable.
  std::function<double(int)> path_from_robot;
  /// Path length (m) between the approach poses of tables i and j.
  std::function<double(int, int)> path_between;
  /// The PLSA's semantic similarity of the query to table i (ch. 4 eq. 5); nullopt where the
  /// semantic memory holds no labelled image of table i. Unset without a semantic model.
  std::function<std::optional<double>(int)> similarity;
  /// The direct-match score of the query against table i's labels; nullopt where never seen.
  std::function<std::optional<int>(int)> direct_match;
  /// Why `similarity` is undefined for every table ("no known word in the request", "empty
  /// request", "no semantic model"), or "".
  std::string no_similarity;
  /// The request has no key word at all (direct matching has nothing to match either).
  bool empty_request{false};
  /// An informed policy that could not decide and asked its fallback writes why here.
  std::string* note{nullptr};
};

/// What the informed policies need besides the context (scenarios' `semantics` section).
struct PolicyOptions {
  std::string fallback{"tsp"};  // asked when the semantic memory cannot rank
  double temperature{0.05};     // expected_time: P(table) = softmax(SS / temperature)
  double travel_speed_mps{0.35};
  double inspection_s{5.0};  // per table inspected before the right one
};

class SearchPolicy {
 public:
  virtual ~SearchPolicy() = default;
  virtual std::string name() const = 0;
  /// Privileges this policy uses (recorded in every result row); empty for honest policies.
  virtual std::vector<std::string> privileges() const { return {}; }
  /// The next table to inspect, one of ctx.unvisited.
  virtual int Next(const SearchContext& ctx, Rng* rng) = 0;
};

/// The names MakeSearchPolicy knows.
const std::vector<std::string>& SearchPolicyNames();

/// Whether a policy ranks by the semantic memory (it needs a semantic model and a passive
/// learning phase or earlier queries to have anything to rank by).
bool IsInformedPolicy(const std::string& name);

/// The privileges policy `name` declares (what its rows record): {"ground_truth_container"}
/// for ground_truth, none for the honest ones. Only a policy that declares one is handed the
/// privileged interface. @throws std::invalid_argument for an unknown name.
std::vector<std::string> DeclaredPrivileges(const std::string& name);

/// @param privileged required by a policy that declares a privilege, and refused (must be
/// null) for one that declares none, so an honest policy cannot reach ground truth.
/// @throws std::invalid_argument for an unknown name, a missing or undeclared privilege, or a
/// fallback that is itself informed.
std::unique_ptr<SearchPolicy> MakeSearchPolicy(const std::string& name,
                                               const Privileged* privileged,
                                               const PolicyOptions& options = {});

/// The visiting order of `ctx.unvisited` that minimizes the expected time to reach the table
/// holding the object, sum_k P(t_k) T(t_k), with T the arrival time along the order (travel at
/// options.travel_speed_mps plus options.inspection_s per table inspected before) and P over
/// the unvisited tables. Exact (dynamic programming over subsets) for up to 12 tables;
/// beyond, the greedy order by P / travel time improved by adjacent swaps.
std::vector<int> ExpectedTimeOrder(const SearchContext& ctx, const std::vector<double>& p,
                                   const PolicyOptions& options);

/// Exact shortest open tour (Held-Karp) from the robot over `ctx.unvisited`; returns the
/// visiting order. @throws std::invalid_argument for more than 16 tables.
std::vector<int> ShortestTour(const SearchContext& ctx);

}  // namespace seekbench::planning
