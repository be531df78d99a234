#pragma once
/// Validity of a home, checked for every generated one: every table reachable by the robot's
/// footprint from the start at a pose from which it can see the top, no interpenetrating
/// geometry, doors wide enough, objects on their tables. (Stability under physics is checked
/// where physics runs: sim's World::Settle in the episode runner and the scene tests.)

#include <string>
#include <vector>

#include "scenes/scene_spec.h"

namespace seekbench::scenes {

struct ValidateParams {
  double robot_radius_m{0.28};
  double clearance_margin_m{0.07};  // as the agent's inflation
  double door_margin_m{0.2};        // door width >= robot diameter + this
  double view_distance_min_m{0.5};  // table edge to robot centre, for a view of the top
  double view_distance_max_m{1.1};
  double grid_m{0.05};
};

/// Problems found, each a sentence naming the element; empty when valid.
std::vector<std::string> Validate(const SceneSpec& spec, const ValidateParams& params = {});

}  // namespace seekbench::scenes
