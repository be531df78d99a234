#pragma once
/// A 2D occupancy grid over the prior map, inflated by the robot's footprint radius so the
/// holonomic, round base plans as a point; with a clearance field for path costs, and a layer
/// of obstacles the base laser saw that the prior map does not show (a closed door, a person
/// in a doorway, a box on the floor), marked where beams end and cleared where beams pass.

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
  /// True where the robot's centre may be.
  bool Free(const Eigen::Vector2i& c) const {
    return InBounds(c) && !blocked_[Index(c)] && !seen_hard_[Index(c)];
  }
  /// True where the robot's centre keeps its full margin (radius + inflation_margin_m).
  bool Comfortable(const Eigen::Vector2i& c) const {
    return InBounds(c) && !tight_[Index(c)] && !seen_soft_[Index(c)];
  }
  /// Raw obstacle of the prior map (before inflation).
  bool Occupied(const Eigen::Vector2i& c) const { return InBounds(c) && occupied_[Index(c)]; }
  /// An obstacle the laser saw that the prior map does not show.
  bool SeenObstacle(const Eigen::Vector2i& c) const {
    return InBounds(c) && evidence_[Index(c)] >= kObstacleEvidence;
  }
  int num_seen_obstacles() const { return num_seen_; }
  /// Distance (m) from the cell to the nearest raw obstacle of the prior map.
  double Clearance(const Eigen::Vector2i& c) const { return clearance_[Index(c)]; }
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
  GridParams p_;
  Eigen::Vector2d origin_;
  int width_{0}, height_{0};
  std::vector<std::uint8_t> occupied_, blocked_, tight_;
  std::vector<float> clearance_;
  std::vector<std::int8_t> evidence_;
  std::vector<std::uint32_t> hit_stamp_;  // the scan that last hit a cell
  std::uint32_t scan_stamp_{0};
  std::vector<std::uint16_t> seen_hard_, seen_soft_;  // how many seen obstacles inflate a cell
  std::vector<Eigen::Vector2i> hard_disk_, soft_disk_;
  int num_seen_{0};
  bool changed_{false};
};

}  // namespace seekbench::planning
