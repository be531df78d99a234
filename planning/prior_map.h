#pragma once
/// The map the scenario grants the agent a priori, never the objects: with `prior_map:
/// rooms_and_tables` the building plan (walls, doors, rooms, furniture) and the containers; with
/// `rooms` the walls, doors and rooms only; with `none` only the home's bounding rectangle as
/// one room.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/types.h"

namespace seekbench::planning {

struct MapRect {
  double x0_m{0}, y0_m{0}, x1_m{0}, y1_m{0};
};

struct MapRoom {
  std::string name;
  std::string type;
  MapRect rect;
};

struct MapWall {
  Eigen::Vector2d a, b;
  double thickness_m{0.1};
};

struct MapDoor {
  std::string name;
  int room_a{-1}, room_b{-1};
  Eigen::Vector2d center;
  double width_m{1.0};
  Eigen::Vector2d axis{0, 1};  // unit vector along the opening
};

struct MapTable {
  std::string name;
  int room{-1};
  Pose2 pose;  // centre of the top, heading of the long side
  double length_m{0}, width_m{0}, height_m{0};
};

/// Furniture that is not a container: an obstacle on the floor plan.
struct MapObstacle {
  Pose2 pose;  // centre of the footprint
  double length_m{0}, width_m{0};
};

struct PriorMap {
  /// False where the scenario withholds the containers (`prior_map: rooms` or `none`): the
  /// agent explores for them.
  bool complete{true};
  MapRect footprint;
  std::vector<MapRoom> rooms;
  std::vector<MapWall> walls;
  std::vector<MapDoor> doors;
  std::vector<MapTable> tables;
  std::vector<MapObstacle> obstacles;
};

}  // namespace seekbench::planning
