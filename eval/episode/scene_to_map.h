#pragma once
/// What the scenario grants the agent: the prior map derived from the ground-truth scene
/// (walls, doors, rooms and tables; never objects). The privileged ground truth is
/// eval/episode/ground_truth.h.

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

}  // namespace seekbench::eval
