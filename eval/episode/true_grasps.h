#pragma once
/// Grasps on an object's true surface: whether a task is feasible, as the harness sees it (the
/// agent never calls this). Grasps are synthesized on the object's visual mesh, sampled every
/// few millimetres with no camera, and planned as the agent plans them
/// (planning/grasp_planner.h) with the base on the home's free floor (walls, doors, furniture
/// and tables). `seekbench catalog grasps` and deliveries' `queries.targets: graspable` use it.

#include <Eigen/Core>
#include <vector>

#include "planning/grasp_planner.h"
#include "planning/occupancy_grid.h"
#include "robots/shelly.h"
#include "scenes/catalog.h"
#include "scenes/scene_spec.h"

namespace seekbench::eval {

/// The model's true surface at its place in `spec`, a point every `step_m` or closer.
std::vector<Eigen::Vector3d> SampledSurface(const scenes::CategoryModel& model,
                                            const scenes::ObjectInstance& o, double step_m);

/// Grasps for `robot`'s arm on `o`'s true surface, the base on `grid` (a grid of the home's
/// prior map, PriorMapFromScene), ranked as the agent ranks them from the scene's start pose.
planning::GraspPlan TrueSurfaceGrasps(const scenes::SceneSpec& spec,
                                      const scenes::ObjectInstance& o,
                                      const planning::OccupancyGrid& grid,
                                      const robots::ShellyParams& robot,
                                      const planning::GraspParams& params);

}  // namespace seekbench::eval
