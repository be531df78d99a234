#pragma once
/// Frontier-based exploration (Yamauchi 1997): frontier cells are known-free cells of the
/// occupancy grid next to unknown ones; adjacent frontier cells form a frontier. The robot
/// drives to the nearest frontier it can reach through known free space, looks, and repeats.

#include <Eigen/Core>
#include <vector>

#include "planning/occupancy_grid.h"

namespace seekbench::planning {

struct FrontierParams {
  /// Frontiers with fewer cells are ignored (gaps between chair legs, beam aliasing).
  int min_cells{6};
  /// Goals within this of one given up on (reached without the frontier going away, or
  /// unreachable) are skipped.
  double blacklist_radius_m{0.5};
  /// A frontier is driven to from the reachable cell within this of it nearest its centroid.
  double reach_m{0.35};
  /// Every tunable with its range (core/params.h).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("min_cells", &min_cells, 1, 60);
    a->Visit("blacklist_radius_m", &blacklist_radius_m, 0.0, 5.0);
    a->Visit("reach_m", &reach_m, 0.0, 3.5);
  }
};

struct Frontier {
  Eigen::Vector2d goal_W{0, 0};       // the frontier cell nearest the robot through free space
  Eigen::Vector2d unknown_dir{1, 0};  // unit: from the goal toward the unknown next to it
  double distance_m{0};               // grid path length from the robot to the goal
  int cells{0};
};

/// True if cell c is a frontier cell: known, no obstacle of the map or seen, with an unknown
/// 4-neighbour.
bool IsFrontierCell(const OccupancyGrid& grid, const Eigen::Vector2i& c);

/// True if a frontier cell lies within radius_m of p_W.
bool NearFrontier(const OccupancyGrid& grid, const Eigen::Vector2d& p_W, double radius_m);

/// The frontiers reachable from `from_W` through cells that are known and free, nearest first.
/// `blacklist` holds goals given up on.
std::vector<Frontier> FindFrontiers(const OccupancyGrid& grid, const Eigen::Vector2d& from_W,
                                    const std::vector<Eigen::Vector2d>& blacklist,
                                    const FrontierParams& params);

}  // namespace seekbench::planning
