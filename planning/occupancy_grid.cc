#include "planning/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace seekbench::planning {
namespace {

// Signed distance-like test: is point p inside the oriented rectangle (centre c, yaw,
// half-extents hx, hy)?
bool InRect(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double yaw, double hx, double hy) {
  const Eigen::Vector2d d = p - c;
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  return std::abs(cs * d.x() + sn * d.y()) <= hx && std::abs(-sn * d.x() + cs * d.y()) <= hy;
}

}  // namespace

OccupancyGrid::OccupancyGrid(const PriorMap& map, const GridParams& params) : p_(params) {
  const double pad = 0.5;
  origin_ = Eigen::Vector2d(map.footprint.x0_m - pad, map.footprint.y0_m - pad);
  width_ = static_cast<int>(
      std::ceil((map.footprint.x1_m - map.footprint.x0_m + 2 * pad) / p_.resolution_m));
  height_ = static_cast<int>(
      std::ceil((map.footprint.y1_m - map.footprint.y0_m + 2 * pad) / p_.resolution_m));
  const int n = width_ * height_;
  occupied_.assign(n, 0);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const Eigen::Vector2d p = ToWorld({x, y});
      bool occ = p.x() < map.footprint.x0_m || p.y() < map.footprint.y0_m ||
                 p.x() > map.footprint.x1_m || p.y() > map.footprint.y1_m;
      for (const auto& w : map.walls) {
        if (occ) break;
        const Eigen::Vector2d ab = w.b - w.a;
        occ = InRect(p, 0.5 * (w.a + w.b), std::atan2(ab.y(), ab.x()),
                     0.5 * ab.norm() + 0.5 * w.thickness_m, 0.5 * w.thickness_m);
      }
      for (const auto& t : map.tables) {
        if (occ) break;
        occ = InRect(p, t.pose.position(), t.pose.yaw_rad, 0.5 * t.length_m, 0.5 * t.width_m);
      }
      for (const auto& o : map.obstacles) {
        if (occ) break;
        occ = InRect(p, o.pose.position(), o.pose.yaw_rad, 0.5 * o.length_m, 0.5 * o.width_m);
      }
      occupied_[y * width_ + x] = occ;
    }
  }
  // Brushfire distance transform (8-connected, exact enough at 5 cm for costs and inflation).
  clearance_.assign(n, 1e9f);
  std::priority_queue<std::pair<float, int>, std::vector<std::pair<float, int>>, std::greater<>> q;
  for (int i = 0; i < n; ++i) {
    if (occupied_[i]) {
      clearance_[i] = 0.0f;
      q.push({0.0f, i});
    }
  }
  const float r = static_cast<float>(p_.resolution_m);
  while (!q.empty()) {
    const auto [d, i] = q.top();
    q.pop();
    if (d > clearance_[i]) continue;
    const int x = i % width_, y = i / width_;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
        const float nd = d + r * ((dx && dy) ? 1.41421356f : 1.0f);
        const int j = ny * width_ + nx;
        if (nd < clearance_[j]) {
          clearance_[j] = nd;
          q.push({nd, j});
        }
      }
    }
  }
  blocked_.assign(n, 0);
  const float inflate = static_cast<float>(p_.robot_radius_m + p_.inflation_margin_m);
  for (int i = 0; i < n; ++i) blocked_[i] = clearance_[i] < inflate;
}

Eigen::Vector2i OccupancyGrid::ToCell(const Eigen::Vector2d& p_W) const {
  return {static_cast<int>(std::floor((p_W.x() - origin_.x()) / p_.resolution_m)),
          static_cast<int>(std::floor((p_W.y() - origin_.y()) / p_.resolution_m))};
}

Eigen::Vector2d OccupancyGrid::ToWorld(const Eigen::Vector2i& c) const {
  return origin_ + (c.cast<double>() + Eigen::Vector2d(0.5, 0.5)) * p_.resolution_m;
}

bool OccupancyGrid::SegmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * p_.resolution_m))));
  for (int i = 0; i <= steps; ++i) {
    if (!Free(ToCell(a + (b - a) * (static_cast<double>(i) / steps)))) return false;
  }
  return true;
}

}  // namespace seekbench::planning
