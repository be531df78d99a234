#pragma once
/// A 2D occupancy grid over the prior map, inflated by the robot's footprint radius so the
/// holonomic, round base plans as a point; with a clearance field for path costs, and a layer
/// of obstacles the base laser saw that the prior map does not show (a closed door, a person
/// in a doorway, a box on the floor), marked where beams end and cleared where beams pass.
/// Where the prior map does not show every container (`PriorMap::complete` false), a cell is
/// unknown until the head camera has seen it (containers are found in its frames, so what the
/// laser alone saw is not explored): known free cells next to unknown ones are the frontiers
/// the robot explores (frontier.h). Containers found on the way are added to the map.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planning/prior_map.h"

namespace seekbench::planning {

struct GridParams {
  double resolution_m{0.05};
  double robot_radius_m{0.28};
  /// The robot's centre never comes closer than radius + hard_margin_m to an obstacle ...
  double hard_margin_m{0.02};
  /// ... and comes closer than radius + inflation_margin_m only where it must (a narrow door).
  double inflation_margin_m{0.07};
  /// Laser hits farther than this are not marked (angle and pose errors grow with range).
  double laser_mark_range_m{4.0};
  /// A hit this close to a mapped obstacle is the map's (pose error), not a new obstacle.
  double map_tolerance_m{0.15};
  /// Every tunable with its range (core/params.h); robot_radius_m comes from the robot model.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("resolution_m", &resolution_m, 0.001, 1.0);
    a->Visit("hard_margin_m", &hard_margin_m, 0.0, 1.0);
    a->Visit("inflation_margin_m", &inflation_margin_m, 0.0, 1.0);
    a->Visit("laser_mark_range_m", &laser_mark_range_m, 0.0, 40.0);
    a->Visit("map_tolerance_m", &map_tolerance_m, 0.0, 1.5);
  }
};

class OccupancyGrid {
 public:
  /// Rasterizes walls, tables and furniture of `map`, then inflates.
  OccupancyGrid(const PriorMap& map, const GridParams& params);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return p_.resolution_m; }
  Eigen::Vector2i ToCell(const Eigen::Vector2d& p_W) const;
  Eigen::Vector2d ToWorld(const Eigen::Vector2i& c) const;
  bool InBounds(const Eigen::Vector2i& c) const {
    return c.x() >= 0 && c.y() >= 0 && c.x() < width_ && c.y() < height_;
  }
  /// True where the robot's centre may be: no obstacle within its radius (+ hard_margin_m),
  /// and, on a map without its containers, seen by the camera (a table top the laser passes
  /// under may stand in what it has not seen).
  bool Free(const Eigen::Vector2i& c) const {
    return InBounds(c) && !blocked_[Index(c)] && !seen_hard_[Index(c)] && known_[Index(c)];
  }
  /// True where the robot's centre keeps its full margin (radius + inflation_margin_m).
  bool Comfortable(const Eigen::Vector2i& c) const {
    return InBounds(c) && !tight_[Index(c)] && !seen_soft_[Index(c)] && known_[Index(c)];
  }
  /// Raw obstacle of the prior map (before inflation).
  bool Occupied(const Eigen::Vector2i& c) const { return InBounds(c) && occupied_[Index(c)]; }
  /// An obstacle the laser saw that the prior map does not show.
  bool SeenObstacle(const Eigen::Vector2i& c) const {
    return InBounds(c) && evidence_[Index(c)] >= kObstacleEvidence;
  }
  /// True where a base-laser beam passed through the cell (under a table's top, between its
  /// legs; never inside a solid block).
  bool LaserCrossed(const Eigen::Vector2i& c) const { return InBounds(c) && crossed_[Index(c)]; }
  /// A seen obstacle that the base laser, not the camera, saw.
  bool LaserObstacle(const Eigen::Vector2i& c) const {
    return SeenObstacle(c) && !pinned_[Index(c)];
  }
  int num_seen_obstacles() const { return num_seen_; }
  /// True where the prior map, the camera or an added obstacle told what the cell holds.
  bool Known(const Eigen::Vector2i& c) const { return InBounds(c) && known_[Index(c)]; }
  /// Marks obstacles the head camera saw above the base laser's plane (table tops, overhangs:
  /// the laser passes under them) at these points, for good: the laser never clears them.
  /// Points the prior map explains are skipped. True if any cell stopped being free.
  bool AddCameraObstacles(const std::vector<Eigen::Vector2d>& points_W);
  /// Marks known the cells on the top-down rays from the camera to what it saw.
  void MarkSeen(const Eigen::Vector2d& from_W, const std::vector<Eigen::Vector2d>& to_W);
  /// Marks the disk known: the robot stands there, so it is free of obstacles.
  void MarkKnown(const Eigen::Vector2d& center_W, double radius_m);
  /// Adds a rectangular obstacle (a container found while exploring) to the raw map and its
  /// inflation: centre, heading of the long side and full extents.
  void AddObstacle(const Pose2& pose, double length_m, double width_m);
  /// Distance (m) from the cell to the nearest raw obstacle of the prior map.
  double Clearance(const Eigen::Vector2i& c) const { return clearance_[Index(c)]; }
  /// True if the straight segment a-b crosses a wall of the prior map (an arm does not reach
  /// through one; the base may stand free beside a table on the wall's other side).
  bool CrossesWall(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// Distance (m) from `p` to the nearest face of a wall of the prior map (negative inside
  /// one); infinity on a map without walls.
  double WallGap(const Eigen::Vector2d& p) const;
  /// True if the straight segment a-b stays in free (or, with `comfortable`, comfortable) cells.
  bool SegmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   bool comfortable = false) const;

  /// Integrates one base-laser scan in W: beam i runs from `sensor_W` to `ends_W[i]` and hit
  /// something there if `hit[i]`. Hits become obstacles unless the prior map explains them;
  /// cells a beam crossed lose their evidence. True if any cell became or stopped being free.
  bool IntegrateScan(const Eigen::Vector2d& sensor_W, const std::vector<Eigen::Vector2d>& ends_W,
                     const std::vector<std::uint8_t>& hit);

 private:
  static constexpr int kObstacleEvidence = 2, kMaxEvidence = 6;
  int Index(const Eigen::Vector2i& c) const { return c.y() * width_ + c.x(); }
  // Adds (+1) or removes (-1) a seen obstacle's inflation around cell i.
  void Stamp(int i, int sign);
  // Brushfire from the cells queued with their clearance; updates blocked_ and tight_.
  void Propagate(std::vector<int> seeds);
  GridParams p_;
  Eigen::Vector2d origin_;
  int width_{0}, height_{0};
  std::vector<std::uint8_t> occupied_, blocked_, tight_, known_;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> walls_;  // the prior map's, a to b
  std::vector<double> wall_half_m_;                                  // half their thickness
  std::vector<float> clearance_;
  std::vector<std::int8_t> evidence_;
  std::vector<std::uint8_t> pinned_;      // seen by the camera: never cleared
  std::vector<std::uint8_t> crossed_;     // a laser beam passed
  std::vector<std::uint32_t> hit_stamp_;  // the scan that last hit a cell
  std::uint32_t scan_stamp_{0};
  std::vector<std::uint16_t> seen_hard_, seen_soft_;  // how many seen obstacles inflate a cell
  std::vector<Eigen::Vector2i> hard_disk_, soft_disk_;
  int num_seen_{0};
  bool changed_{false};
};

}  // namespace seekbench::planning
