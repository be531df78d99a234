#include "planning/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "core/geometry2d.h"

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
  for (const auto& w : map.walls) {
    walls_.emplace_back(w.a, w.b);
    wall_half_m_.push_back(0.5 * w.thickness_m);
  }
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
  blocked_.assign(n, 0);
  tight_.assign(n, 0);
  std::vector<int> seeds;
  for (int i = 0; i < n; ++i) {
    if (occupied_[i]) clearance_[i] = 0.0f, seeds.push_back(i);
  }
  Propagate(std::move(seeds));
  // A complete map tells every cell; otherwise only its obstacles are known.
  known_.assign(n, map.complete ? 1 : 0);
  for (int i = 0; i < n; ++i) known_[i] = known_[i] || occupied_[i];
  evidence_.assign(n, 0);
  pinned_.assign(n, 0);
  crossed_.assign(n, 0);
  hit_stamp_.assign(n, 0);
  seen_hard_.assign(n, 0);
  seen_soft_.assign(n, 0);
  const float hard = static_cast<float>(p_.robot_radius_m + p_.hard_margin_m);
  const float soft = static_cast<float>(p_.robot_radius_m + p_.inflation_margin_m);
  const int rs = static_cast<int>(std::ceil(soft / p_.resolution_m));
  for (int dy = -rs; dy <= rs; ++dy) {
    for (int dx = -rs; dx <= rs; ++dx) {
      const double d = p_.resolution_m * std::hypot(dx, dy);
      if (d < hard) hard_disk_.push_back({dx, dy});
      if (d < soft) soft_disk_.push_back({dx, dy});
    }
  }
}

void OccupancyGrid::Propagate(std::vector<int> seeds) {
  std::priority_queue<std::pair<float, int>, std::vector<std::pair<float, int>>, std::greater<>> q;
  for (int i : seeds) q.push({clearance_[i], i});
  const float r = static_cast<float>(p_.resolution_m);
  const float hard = static_cast<float>(p_.robot_radius_m + p_.hard_margin_m);
  const float soft = static_cast<float>(p_.robot_radius_m + p_.inflation_margin_m);
  while (!q.empty()) {
    const auto [d, i] = q.top();
    q.pop();
    if (d > clearance_[i]) continue;
    blocked_[i] = d < hard;
    tight_[i] = d < soft;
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
}

bool OccupancyGrid::AddCameraObstacles(const std::vector<Eigen::Vector2d>& points_W) {
  changed_ = false;
  for (const auto& p : points_W) {
    const Eigen::Vector2i c = ToCell(p);
    if (!InBounds(c)) continue;
    const int i = Index(c);
    if (pinned_[i] || clearance_[i] < p_.map_tolerance_m) continue;
    pinned_[i] = known_[i] = 1;
    const bool was = evidence_[i] >= kObstacleEvidence;
    evidence_[i] = kMaxEvidence;
    if (!was) Stamp(i, 1);
  }
  return changed_;
}

void OccupancyGrid::MarkSeen(const Eigen::Vector2d& from_W,
                             const std::vector<Eigen::Vector2d>& to_W) {
  const double step = 0.5 * p_.resolution_m;
  for (const auto& q : to_W) {
    const Eigen::Vector2d d = q - from_W;
    const double range = d.norm();
    if (range < 1e-6) continue;
    const Eigen::Vector2d u = d / range;
    for (double s = 0; s <= range; s += step) {
      const Eigen::Vector2i c = ToCell(from_W + s * u);
      if (!InBounds(c)) break;
      known_[Index(c)] = 1;
    }
    if (InBounds(ToCell(q))) known_[Index(ToCell(q))] = 1;  // the steps may stop short of it
  }
}

void OccupancyGrid::MarkKnown(const Eigen::Vector2d& center_W, double radius_m) {
  const Eigen::Vector2i c = ToCell(center_W);
  const int r = static_cast<int>(std::ceil(radius_m / p_.resolution_m));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const Eigen::Vector2i n = c + Eigen::Vector2i(dx, dy);
      if (InBounds(n) && p_.resolution_m * std::hypot(dx, dy) <= radius_m) known_[Index(n)] = 1;
    }
  }
}

void OccupancyGrid::AddObstacle(const Pose2& pose, double length_m, double width_m) {
  const double reach = 0.5 * std::hypot(length_m, width_m) + p_.resolution_m;
  const Eigen::Vector2i lo = ToCell(pose.position() - Eigen::Vector2d(reach, reach));
  const Eigen::Vector2i hi = ToCell(pose.position() + Eigen::Vector2d(reach, reach));
  std::vector<int> seeds;
  for (int y = std::max(0, lo.y()); y <= std::min(height_ - 1, hi.y()); ++y) {
    for (int x = std::max(0, lo.x()); x <= std::min(width_ - 1, hi.x()); ++x) {
      const int i = y * width_ + x;
      if (occupied_[i] ||
          !InRect(ToWorld({x, y}), pose.position(), pose.yaw_rad, 0.5 * length_m, 0.5 * width_m))
        continue;
      occupied_[i] = known_[i] = 1;
      clearance_[i] = 0.0f;
      seeds.push_back(i);
    }
  }
  Propagate(std::move(seeds));
}

void OccupancyGrid::Stamp(int i, int sign) {
  const Eigen::Vector2i c(i % width_, i / width_);
  auto apply = [&](const std::vector<Eigen::Vector2i>& disk, std::vector<std::uint16_t>* layer,
                   bool report) {
    for (const auto& o : disk) {
      const Eigen::Vector2i n = c + o;
      if (!InBounds(n)) continue;
      std::uint16_t& v = (*layer)[Index(n)];
      const bool was = v > 0;
      v = static_cast<std::uint16_t>(v + sign);
      if (report && was != (v > 0) && !blocked_[Index(n)]) changed_ = true;
    }
  };
  apply(hard_disk_, &seen_hard_, true);
  apply(soft_disk_, &seen_soft_, false);
  num_seen_ += sign;
}

bool OccupancyGrid::IntegrateScan(const Eigen::Vector2d& sensor_W,
                                  const std::vector<Eigen::Vector2d>& ends_W,
                                  const std::vector<std::uint8_t>& hit) {
  changed_ = false;
  auto add = [&](int i, int delta) {
    const bool was = evidence_[i] >= kObstacleEvidence;
    evidence_[i] = static_cast<std::int8_t>(std::clamp(evidence_[i] + delta, 0, kMaxEvidence));
    const bool is = evidence_[i] >= kObstacleEvidence;
    if (was != is) Stamp(i, is ? 1 : -1);
  };
  // Cells hit in this scan are not cleared by it: a beam grazing a wall-like obstacle crosses
  // cells that other beams of the same scan hit.
  ++scan_stamp_;
  std::vector<int> hits;
  for (std::size_t k = 0; k < ends_W.size(); ++k) {
    if (!hit[k] || (ends_W[k] - sensor_W).norm() > p_.laser_mark_range_m) continue;
    const Eigen::Vector2i c = ToCell(ends_W[k]);
    if (!InBounds(c) || clearance_[Index(c)] < p_.map_tolerance_m) continue;
    hit_stamp_[Index(c)] = scan_stamp_;
    hits.push_back(Index(c));
  }
  const double res = p_.resolution_m;
  const Eigen::Vector2d g0 = (sensor_W - origin_) / res;  // the sensor in cell units
  // A sensor outside the grid clears nothing (its hits still count).
  const bool inside = g0.x() >= 0 && g0.y() >= 0 && g0.x() < width_ && g0.y() < height_;
  for (std::size_t k = 0; inside && k < ends_W.size(); ++k) {
    const Eigen::Vector2d d = ends_W[k] - sensor_W;
    const double range = d.norm();
    if (range < 1e-6) continue;
    const Eigen::Vector2d u = d / range;
    // Clear every cell the beam crosses up to a cell short of its end: a grid traversal
    // (Amanatides and Woo), one visit per cell, with t the distance along the beam.
    const double clear_to = std::min(range - 2 * res, p_.laser_mark_range_m);
    int cx = static_cast<int>(g0.x()), cy = static_cast<int>(g0.y());
    const int step_x = u.x() > 0 ? 1 : -1, step_y = u.y() > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    const double dt_x = u.x() != 0 ? res / std::abs(u.x()) : inf;
    const double dt_y = u.y() != 0 ? res / std::abs(u.y()) : inf;
    double next_x = u.x() != 0 ? (u.x() > 0 ? cx + 1 - g0.x() : g0.x() - cx) * dt_x : inf;
    double next_y = u.y() != 0 ? (u.y() > 0 ? cy + 1 - g0.y() : g0.y() - cy) * dt_y : inf;
    for (double t = 0; t < clear_to;) {
      const int i = cy * width_ + cx;
      crossed_[i] = 1;
      if (evidence_[i] > 0 && hit_stamp_[i] != scan_stamp_ && !pinned_[i]) add(i, -1);
      if (next_x < next_y) {
        t = next_x;
        next_x += dt_x;
        cx += step_x;
        if (cx < 0 || cx >= width_) break;
      } else {
        t = next_y;
        next_y += dt_y;
        cy += step_y;
        if (cy < 0 || cy >= height_) break;
      }
    }
  }
  for (int i : hits) add(i, 2);
  return changed_;
}

Eigen::Vector2i OccupancyGrid::ToCell(const Eigen::Vector2d& p_W) const {
  return {static_cast<int>(std::floor((p_W.x() - origin_.x()) / p_.resolution_m)),
          static_cast<int>(std::floor((p_W.y() - origin_.y()) / p_.resolution_m))};
}

Eigen::Vector2d OccupancyGrid::ToWorld(const Eigen::Vector2i& c) const {
  return origin_ + (c.cast<double>() + Eigen::Vector2d(0.5, 0.5)) * p_.resolution_m;
}

bool OccupancyGrid::CrossesWall(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return std::any_of(walls_.begin(), walls_.end(),
                     [&](const auto& w) { return SegmentsIntersect(a, b, w.first, w.second); });
}

double OccupancyGrid::WallGap(const Eigen::Vector2d& p) const {
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    gap = std::min(gap, DistanceToSegment(p, walls_[i].first, walls_[i].second) - wall_half_m_[i]);
  }
  return gap;
}

bool OccupancyGrid::SegmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                bool comfortable) const {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * p_.resolution_m))));
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector2i c = ToCell(a + (b - a) * (static_cast<double>(i) / steps));
    if (comfortable ? !Comfortable(c) : !Free(c)) return false;
  }
  return true;
}

}  // namespace seekbench::planning
