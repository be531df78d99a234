#pragma once
/// The same global planning problem as path_planner.h, solved by OMPL in SE(2) (the base is
/// holonomic, so any heading goes): RRT-Connect on the inflated occupancy grid, then OMPL's
/// path simplifier. `seekbench bench planner` measures it against the grid A* the agent uses.

#include <Eigen/Core>
#include <cstdint>

#include "planning/occupancy_grid.h"
#include "planning/path_planner.h"

namespace seekbench::planning {

struct OmplPlanParams {
  double time_limit_s{1.0};  // planning, before simplification
  double simplify_s{0.2};    // PathSimplifier budget
  std::uint32_t seed{1};     // OMPL's RNG is seeded before every call: same inputs, same path
};

/// PlanResult::expanded counts the planner's vertices. Start and goal must be free.
PlanResult PlanPathOmpl(const OccupancyGrid& grid, const Eigen::Vector2d& start_W,
                        const Eigen::Vector2d& goal_W, const OmplPlanParams& params);

}  // namespace seekbench::planning
