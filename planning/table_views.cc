#include "planning/table_views.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

#include "core/geometry2d.h"

namespace seekbench::planning {

std::array<Eigen::Vector2d, 4> TableCorners(const MapTable& t) {
  const double c = std::cos(t.pose.yaw_rad), s = std::sin(t.pose.yaw_rad);
  const Eigen::Vector2d u = 0.5 * t.length_m * Eigen::Vector2d(c, s),
                        v = 0.5 * t.width_m * Eigen::Vector2d(-s, c), o = t.pose.position();
  return {o + u + v, o - u + v, o - u - v, o + u - v};
}

bool SeesTable(const OccupancyGrid& grid, const Eigen::Vector2d& p, const MapTable& t) {
  const Eigen::Vector2d to = t.pose.position() - p;
  const double step = 0.5 * grid.resolution();
  for (double d = 0; d < to.norm(); d += step) {
    const Eigen::Vector2d q = p + to.normalized() * d;
    if (InRect(t.pose, t.length_m, t.width_m, q)) return true;
    if (grid.Occupied(grid.ToCell(q))) return false;
  }
  return true;
}

std::vector<Pose2> TableViews(const PriorMap& map, const OccupancyGrid& grid, const MapTable& t,
                              double approach_distance_m) {
  const double c = std::cos(t.pose.yaw_rad), s = std::sin(t.pose.yaw_rad);
  const Eigen::Vector2d along(c, s), across(-s, c);
  const std::pair<Eigen::Vector2d, double> sides[4] = {{across, 0.5 * t.width_m},
                                                       {-across, 0.5 * t.width_m},
                                                       {along, 0.5 * t.length_m},
                                                       {-along, 0.5 * t.length_m}};
  Eigen::Vector2d room_centre = t.pose.position();
  if (t.room >= 0 && t.room < static_cast<int>(map.rooms.size())) {
    const MapRect& r = map.rooms[t.room].rect;
    room_centre = Eigen::Vector2d(0.5 * (r.x0_m + r.x1_m), 0.5 * (r.y0_m + r.y1_m));
  }
  // A side's view: the first free spot of a few distances from the edge and offsets along it,
  // facing the table's centre.
  auto view = [&](int k) -> std::optional<Pose2> {
    const auto& [n, half] = sides[k];
    const Eigen::Vector2d tangent(-n.y(), n.x());
    const double side_half = k < 2 ? 0.5 * t.length_m : 0.5 * t.width_m;
    for (double extra : {0.0, -0.1, 0.1, 0.2}) {
      for (double offset : {0.0, 0.5, -0.5}) {
        const Eigen::Vector2d p = t.pose.position() + n * (half + approach_distance_m + extra) +
                                  tangent * (offset * side_half);
        if (!grid.Comfortable(grid.ToCell(p)) || !SeesTable(grid, p, t)) continue;
        const Eigen::Vector2d to_centre = t.pose.position() - p;
        return Pose2{p.x(), p.y(), std::atan2(to_centre.y(), to_centre.x())};
      }
    }
    return std::nullopt;
  };
  int best = -1;
  double best_score = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const auto v = view(k);
    if (!v) continue;
    const double score = (k < 2 ? 0.0 : 100.0) + (v->position() - room_centre).norm();
    if (score < best_score) best_score = score, best = k;
  }
  if (best < 0) return {};
  std::vector<Pose2> views{*view(best)};
  // The second view: the opposite side, else the free end nearer the room's centre.
  std::optional<Pose2> second = view(best ^ 1);
  if (!second && best < 2) {
    const auto a = view(2), b = view(3);
    if (a && b) {
      second = (a->position() - room_centre).norm() <= (b->position() - room_centre).norm() ? a : b;
    } else {
      second = a ? a : b;
    }
  }
  if (second) views.push_back(*second);
  return views;
}

std::vector<Eigen::Vector3d> TableSweep(const MapTable& t, const Eigen::Isometry3d& X_WB,
                                        const robots::ShellyParams& robot,
                                        const CameraIntrinsics& K, int max_frames,
                                        double margin_px) {
  const Eigen::Vector3d centre(t.pose.x_m, t.pose.y_m, t.height_m);
  const Eigen::Vector3d along(std::cos(t.pose.yaw_rad), std::sin(t.pose.yaw_rad), 0.0),
      across(-along.y(), along.x(), 0.0);
  // Does the frame aimed at `aim` hold the top's stretch [a, b] along its long axis, side to
  // side? Its corners must project in front of the camera, within the image's width.
  const auto holds = [&](const Eigen::Vector3d& aim, double a, double b) {
    const Eigen::Vector3d aim_B = X_WB.inverse() * aim;
    const auto [pan, tilt] = robots::HeadLookAt(robot, aim_B);
    const Eigen::Isometry3d X_CW = (X_WB * robots::HeadCameraInBase(robot, pan, tilt)).inverse();
    for (double s : {a, b}) {
      for (double w : {-0.5 * t.width_m, 0.5 * t.width_m}) {
        const Eigen::Vector3d p_C = X_CW * (centre + s * along + w * across);
        if (p_C.z() <= 0.0) return false;
        const double u = K.cx + K.fx * p_C.x() / p_C.z();
        if (u < margin_px || u > K.width - margin_px) return false;
      }
    }
    return true;
  };
  const int most = std::max(1, max_frames);
  std::vector<Eigen::Vector3d> aims;
  for (int n = 1; n <= most; ++n) {
    aims.clear();
    bool all = true;
    const double share = t.length_m / n;
    for (int i = 0; i < n; ++i) {
      const double a = -0.5 * t.length_m + i * share;
      aims.push_back(centre + (a + 0.5 * share) * along);
      all = all && holds(aims.back(), a, a + share);
    }
    if (all) break;
  }
  return aims;
}

std::size_t SweepFrameOf(const MapTable& t, const std::vector<Eigen::Vector3d>& sweep,
                         const Eigen::Vector3d& point_W) {
  const Eigen::Vector2d along(std::cos(t.pose.yaw_rad), std::sin(t.pose.yaw_rad));
  const double s = along.dot(point_W.head<2>() - t.pose.position());
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    const double d = std::abs(along.dot(sweep[i].head<2>() - t.pose.position()) - s);
    if (d < best_d) best = i, best_d = d;
  }
  return best;
}

std::optional<Pose2> CloserView(const OccupancyGrid& grid, const MapTable& t,
                                const Eigen::Vector2d& point_W, double distance_m,
                                double bearing_rad) {
  const double c = std::cos(t.pose.yaw_rad), s = std::sin(t.pose.yaw_rad);
  const Eigen::Vector2d along(c, s), across(-s, c);
  const Eigen::Vector2d local(along.dot(point_W - t.pose.position()),
                              across.dot(point_W - t.pose.position()));
  const double hl = 0.5 * t.length_m, hw = 0.5 * t.width_m;
  // Sides as (outward normal, the point's distance to that edge, its offset along it).
  std::vector<std::tuple<double, Eigen::Vector2d, Eigen::Vector2d>> sides = {
      {hw - local.y(), across, t.pose.position() + across * hw + along * local.x()},
      {hw + local.y(), -across, t.pose.position() - across * hw + along * local.x()},
      {hl - local.x(), along, t.pose.position() + along * hl + across * local.y()},
      {hl + local.x(), -along, t.pose.position() - along * hl + across * local.y()}};
  std::sort(sides.begin(), sides.end(),
            [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
  for (const auto& [gap, n, edge] : sides) {
    const Eigen::Vector2d tangent(-n.y(), n.x());
    for (double aside : {0.0, 0.15, -0.15}) {
      const Eigen::Vector2d p = edge + n * distance_m + tangent * aside;
      if (!grid.Comfortable(grid.ToCell(p)) || !SeesTable(grid, p, t)) continue;
      const Eigen::Vector2d to = point_W - p;
      return Pose2{p.x(), p.y(), WrapAngle(std::atan2(to.y(), to.x()) - bearing_rad)};
    }
  }
  return std::nullopt;
}

}  // namespace seekbench::planning
