#pragma once
/// What the scenario grants the agent: the prior map derived from the ground-truth scene
/// (walls, doors, rooms and tables; never objects), and the privileged oracle that only
/// flagged policies receive.

#include "planning/prior_map.h"
#include "planning/search_policy.h"
#include "scenarios/scenario.h"
#include "scenes/scene_spec.h"

namespace seekbench::eval {

/// The prior map of `kind` (the scenario's `prior_map`): rooms_and_tables (walls, doors, rooms,
/// furniture, tables), rooms (walls, doors, rooms) or none (the home's bounding rectangle as
/// one room).
planning::PriorMap PriorMapFromScene(
    const scenes::SceneSpec& spec,
    scenarios::PriorMapKind kind = scenarios::PriorMapKind::kRoomsAndTables);

/// Ground truth behind the Privileged interface (recorded as "ground_truth_container").
class GroundTruthOracle final : public planning::Privileged {
 public:
  explicit GroundTruthOracle(const scenes::SceneSpec& spec) : spec_(spec) {}
  std::optional<int> TargetTable(const std::string& query) const override;

 private:
  const scenes::SceneSpec& spec_;
};

}  // namespace seekbench::eval
