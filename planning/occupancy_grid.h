#pragma once
/// A 2D occupancy grid over the prior map, inflated by the robot's footprint radius so the
/// holonomic, round base plans as a point; with a clearance field for path costs.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planning/prior_map.h"

namespace seekbench::planning {

struct GridParams {
  double resolution_m{0.05};
  double robot_radius_m{0.28};
  double inflation_margin_m{0.07};  // extra clearance beyond the footprint
};

class OccupancyGrid {
 public:
  /// Rasterizes walls and tables of `map`, then inflates.
  OccupancyGrid(const PriorMap& map, const GridParams& params);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return p_.resolution_m; }
  Eigen::Vector2i ToCell(const Eigen::Vector2d& p_W) const;
  Eigen::Vector2d ToWorld(const Eigen::Vector2i& c) const;
  bool InBounds(const Eigen::Vector2i& c) const {
    return c.x() >= 0 && c.y() >= 0 && c.x() < width_ && c.y() < height_;
  }
  /// True where the robot's centre may be (not in an inflated obstacle).
  bool Free(const Eigen::Vector2i& c) const { return InBounds(c) && !blocked_[Index(c)]; }
  /// Raw obstacle (before inflation).
  bool Occupied(const Eigen::Vector2i& c) const { return InBounds(c) && occupied_[Index(c)]; }
  /// Distance (m) from the cell to the nearest raw obstacle.
  double Clearance(const Eigen::Vector2i& c) const { return clearance_[Index(c)]; }
  /// True if the straight segment a-b stays in free cells.
  bool SegmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

 private:
  int Index(const Eigen::Vector2i& c) const { return c.y() * width_ + c.x(); }
  GridParams p_;
  Eigen::Vector2d origin_;
  int width_{0}, height_{0};
  std::vector<std::uint8_t> occupied_, blocked_;
  std::vector<float> clearance_;
};

}  // namespace seekbench::planning
