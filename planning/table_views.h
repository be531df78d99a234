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
#include "robots/shelly.h"

namespace seekbench::planning {

/// The approach pose first (a long side if one is free, among free candidates the one nearest
/// the centre of the table's room, the most open space), then one from another free side if
/// any. Empty if no side is free. `approach_distance_m`: table edge to the robot's centre.
std::vector<Pose2> TableViews(const PriorMap& map, const OccupancyGrid& grid, const MapTable& t,
                              double approach_distance_m);

/// A closer look at `point_W` on table t: from `distance_m` off the edge nearest it (then the
/// others, nearest first), across from it or up to 15 cm aside, turned so that the point lies
/// `bearing_rad` to the robot's left (0: facing it); nullopt if no such spot is free or sees
/// the table.
std::optional<Pose2> CloserView(const OccupancyGrid& grid, const MapTable& t,
                                const Eigen::Vector2d& point_W, double distance_m,
                                double bearing_rad = 0.0);

/// Where the head aims, one frame each, to see all of table t's top from the robot at `X_WB`:
/// its centre when one frame holds the top from side to side (`margin_px` inside the image's
/// width), else points along its long axis, evenly spread, each frame holding its share of the
/// top; at most `max_frames` (then the top's ends may stay out of view).
std::vector<Eigen::Vector3d> TableSweep(const MapTable& t, const Eigen::Isometry3d& X_WB,
                                        const robots::ShellyParams& robot,
                                        const CameraIntrinsics& K, int max_frames,
                                        double margin_px);

/// Which frame of `sweep` (TableSweep's aims at table t) holds `point_W`: the one whose aim is
/// nearest along the table's long axis (the end frames hold what lies beyond the ends).
std::size_t SweepFrameOf(const MapTable& t, const std::vector<Eigen::Vector3d>& sweep,
                         const Eigen::Vector3d& point_W);

/// The corners of table t's top, counter-clockwise.
std::array<Eigen::Vector2d, 4> TableCorners(const MapTable& t);

/// True if no raw obstacle of the grid (wall, furniture) lies between p and table t's edge.
bool SeesTable(const OccupancyGrid& grid, const Eigen::Vector2d& p, const MapTable& t);

}  // namespace seekbench::planning
