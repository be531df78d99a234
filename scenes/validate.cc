#include "scenes/validate.h"

#include <cmath>
#include <cstdint>
#include <deque>
#include <sstream>

namespace seekbench::scenes {
namespace {

// Axis-aligned bounding half-extents of an oriented rectangle.
Eigen::Vector2d HalfExtents(double yaw, double l, double w) {
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  return {0.5 * (c * l + s * w), 0.5 * (s * l + c * w)};
}

struct Box {
  std::string name;
  Pose2 pose;
  double l, w;
};

}  // namespace

std::vector<std::string> Validate(const SceneSpec& spec, const ValidateParams& p) {
  std::vector<std::string> problems;
  auto fail = [&](const std::string& s) { problems.push_back(s); };
  const double min_door = 2 * p.robot_radius_m + p.door_margin_m;
  for (const auto& d : spec.doors) {
    if (d.width_m < min_door) {
      std::ostringstream os;
      os << "door " << d.name << " is " << d.width_m << " m wide, less than the robot's "
         << min_door;
      fail(os.str());
    }
  }
  std::vector<Box> boxes;
  for (const auto& t : spec.tables)
    boxes.push_back({"table " + t.name, t.pose, t.length_m, t.width_m});
  for (const auto& f : spec.furniture)
    boxes.push_back({f.kind + " " + f.name, f.pose, f.length_m, f.width_m});
  // No furniture overlaps furniture or crosses a wall; each stands inside its room.
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Eigen::Vector2d hi = HalfExtents(boxes[i].pose.yaw_rad, boxes[i].l, boxes[i].w);
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const Eigen::Vector2d hj = HalfExtents(boxes[j].pose.yaw_rad, boxes[j].l, boxes[j].w);
      const Eigen::Vector2d d = (boxes[i].pose.position() - boxes[j].pose.position()).cwiseAbs();
      if (d.x() < hi.x() + hj.x() && d.y() < hi.y() + hj.y()) {
        fail(boxes[i].name + " overlaps " + boxes[j].name);
      }
    }
    for (const auto& w : spec.walls) {
      // Sample the wall's centre line against the box (walls are straight and boxes small).
      const int n = std::max(2, static_cast<int>((w.b - w.a).norm() / 0.02));
      for (int k = 0; k <= n; ++k) {
        const Eigen::Vector2d q = w.a + (w.b - w.a) * (static_cast<double>(k) / n);
        if (DistanceToRect(boxes[i].pose, boxes[i].l, boxes[i].w, q) < 0.5 * w.thickness_m) {
          fail(boxes[i].name + " intersects a wall");
          k = n + 1;
        }
      }
    }
  }
  for (const auto& o : spec.objects) {
    if (o.table < 0 || o.table >= static_cast<int>(spec.tables.size())) {
      fail("object " + o.name + " is on no table");
      continue;
    }
    const Table& t = spec.tables[o.table];
    if (DistanceToRect(t.pose, t.length_m, t.width_m, o.position_W.head<2>()) > 0 ||
        std::abs(o.position_W.z() - t.height_m) > 1e-6) {
      fail("object " + o.name + " is not on the top of table " + t.name);
    }
  }
  // Reachability: flood fill of the robot centre's free space from the start.
  const double res = p.grid_m, inflate = p.robot_radius_m + p.clearance_margin_m;
  const Rect& fp = spec.footprint;
  const int W = static_cast<int>(std::ceil(fp.width() / res)),
            H = static_cast<int>(std::ceil(fp.depth() / res));
  auto centre = [&](int x, int y) {
    return Eigen::Vector2d(fp.x0_m + (x + 0.5) * res, fp.y0_m + (y + 0.5) * res);
  };
  std::vector<std::uint8_t> free(static_cast<std::size_t>(W) * H, 0);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      const Eigen::Vector2d q = centre(x, y);
      bool ok = fp.Contains(q, inflate);
      for (const auto& w : spec.walls)
        ok = ok && DistanceToSegment(q, w.a, w.b) > inflate + 0.5 * w.thickness_m;
      for (const auto& b : boxes) ok = ok && DistanceToRect(b.pose, b.l, b.w, q) > inflate;
      free[y * W + x] = ok;
    }
  }
  const int sx = static_cast<int>((spec.robot_start.x_m - fp.x0_m) / res);
  const int sy = static_cast<int>((spec.robot_start.y_m - fp.y0_m) / res);
  if (sx < 0 || sy < 0 || sx >= W || sy >= H || !free[sy * W + sx]) {
    fail("the robot's start pose is not in free space");
    return problems;
  }
  std::vector<std::uint8_t> reached(free.size(), 0);
  std::deque<int> queue{sy * W + sx};
  reached[sy * W + sx] = 1;
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const int x = i % W, y = i / W;
    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
      const int j = ny * W + nx;
      if (free[j] && !reached[j]) reached[j] = 1, queue.push_back(j);
    }
  }
  for (const auto& t : spec.tables) {
    bool viewable = false;
    for (int y = 0; y < H && !viewable; ++y) {
      for (int x = 0; x < W && !viewable; ++x) {
        if (!reached[y * W + x]) continue;
        const double d = DistanceToRect(t.pose, t.length_m, t.width_m, centre(x, y));
        viewable = d >= p.view_distance_min_m && d <= p.view_distance_max_m;
      }
    }
    if (!viewable) fail("table " + t.name + " cannot be reached close enough to see its top");
  }
  return problems;
}

}  // namespace seekbench::scenes
