#pragma once
/// Where the robot looks at a table from: poses facing its centre from a free side, from which
/// no wall or furniture of the grid's map stands between the robot and the table.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "core/types.h"
#include "planning/occupancy_grid.h"
#include "planning/prior_map.h"

namespace seekbench::planning {

/// The approach pose first (a long side if one is free, among free candidates the one nearest
/// the centre of the table's room, the most open space), then one from another free side if
/// any. Empty if no side is free. `approach_distance_m`: table edge to the robot's centre.
std::vector<Pose2> TableViews(const PriorMap& map, const OccupancyGrid& grid, const MapTable& t,
                              double approach_distance_m);

/// A closer look at `point_W` on table t: from `distance_m` off the edge nearest it (then the
/// others, nearest first), across from it or up to 15 cm aside, facing it; nullopt if no such
/// spot is free or sees the table.
std::optional<Pose2> CloserView(const OccupancyGrid& grid, const MapTable& t,
                                const Eigen::Vector2d& point_W, double distance_m);

/// The corners of table t's top, counter-clockwise.
std::array<Eigen::Vector2d, 4> TableCorners(const MapTable& t);

/// True if no raw obstacle of the grid (wall, furniture) lies between p and table t's edge.
bool SeesTable(const OccupancyGrid& grid, const Eigen::Vector2d& p, const MapTable& t);

}  // namespace seekbench::planning
