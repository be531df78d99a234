#pragma once
// Two 5 x 4 m rooms joined by a 1 m door at (5, 2), one table in each.

#include "planning/prior_map.h"

namespace seekbench::planning::testing {

inline PriorMap TwoRoomMap() {
  PriorMap m;
  m.footprint = {0, 0, 10, 4};
  m.rooms = {{"a", "office", {0, 0, 5, 4}}, {"b", "kitchen", {5, 0, 10, 4}}};
  auto wall = [&](double ax, double ay, double bx, double by) {
    m.walls.push_back({Eigen::Vector2d(ax, ay), Eigen::Vector2d(bx, by), 0.1});
  };
  wall(0, 0, 10, 0);
  wall(0, 4, 10, 4);
  wall(0, 0, 0, 4);
  wall(10, 0, 10, 4);
  wall(5, 0, 5, 1.5);
  wall(5, 2.5, 5, 4);
  m.doors.push_back({"d", 0, 1, Eigen::Vector2d(5, 2), 1.0});
  m.tables.push_back({"A", 0, Pose2{2.0, 3.2, 0.0}, 1.2, 0.6, 0.75});
  m.tables.push_back({"B", 1, Pose2{8.0, 0.8, 0.0}, 1.2, 0.6, 0.75});
  return m;
}

}  // namespace seekbench::planning::testing
