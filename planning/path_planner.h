#pragma once
/// Global path planning on the inflated occupancy grid: A* (8-connected, octile heuristic,
/// a cost for low clearance and a larger one for cells inside the full margin, which a path
/// crosses only where it must, as in a narrow door), then line-of-sight shortcutting over
/// comfortable cells.

#include <Eigen/Core>
#include <vector>

#include "planning/occupancy_grid.h"

namespace seekbench::planning {

enum class PlanStatus { kOk, kStartBlocked, kGoalBlocked, kNoPath };
const char* PlanStatusName(PlanStatus s);

struct PathPlanParams {
  double clearance_preferred_m{0.6};  // below this (from raw obstacles) moves cost more
  double clearance_weight{2.0};
  double tight_weight{4.0};   // extra cost per metre inside radius + inflation margin
  double snap_radius_m{0.4};  // a start/goal in an inflated cell snaps to free space within this
  /// Every tunable with its range (core/params.h).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("clearance_preferred_m", &clearance_preferred_m, 0.0, 6.0);
    a->Visit("clearance_weight", &clearance_weight, 0.0, 20.0);
    a->Visit("tight_weight", &tight_weight, 0.0, 40.0);
    a->Visit("snap_radius_m", &snap_radius_m, 0.0, 4.0);
  }
};

struct PlanResult {
  PlanStatus status{PlanStatus::kNoPath};
  std::vector<Eigen::Vector2d> waypoints;  // start ... goal, in W
  double length_m{0};
  int expanded{0};
};

PlanResult PlanPath(const OccupancyGrid& grid, const Eigen::Vector2d& start_W,
                    const Eigen::Vector2d& goal_W, const PathPlanParams& params);

}  // namespace seekbench::planning
