#pragma once
/// Search policies: which container to inspect next. The executive re-asks after every miss,
/// so a policy can use what it just learned. Built by one explicit factory from a name:
/// random; tsp (the shortest tour over what is left); frontier (the nearest: with a map that
/// lacks its containers, Yamauchi's frontier exploration); ground_truth (privileged).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "planning/prior_map.h"

namespace seekbench::planning {

/// Privileged information (DESIGN.md): off by default, explicit, and recorded with results.
/// The evaluator implements it from ground truth; no agent code does.
class Privileged {
 public:
  virtual ~Privileged() = default;
  /// The table that holds the object requested by `query`, if any.
  virtual std::optional<int> TargetTable(const std::string& query) const = 0;
};

struct SearchContext {
  const PriorMap* map{nullptr};
  std::string query;
  Pose2 robot;                 // the agent's estimate
  std::vector<int> unvisited;  // table indices, never empty when a policy is asked
  /// Path length (m) from the robot to table i's approach pose; infinity if unreachable.
  std::function<double(int)> path_from_robot;
  /// Path length (m) between the approach poses of tables i and j.
  std::function<double(int, int)> path_between;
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

/// @param privileged required by "ground_truth" (may be null for the others).
/// @throws std::invalid_argument for an unknown name or a missing privilege.
std::unique_ptr<SearchPolicy> MakeSearchPolicy(const std::string& name,
                                               const Privileged* privileged);

/// Exact shortest open tour (Held-Karp) from the robot over `ctx.unvisited`; returns the
/// visiting order. @throws std::invalid_argument for more than 16 tables.
std::vector<int> ShortestTour(const SearchContext& ctx);

}  // namespace seekbench::planning
