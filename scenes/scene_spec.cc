#include "scenes/scene_spec.h"

#include <algorithm>
#include <cmath>

namespace seekbench::scenes {

const char* ShapeName(Shape s) {
  switch (s) {
    case Shape::kBox:
      return "box";
    case Shape::kCylinder:
      return "cylinder";
    case Shape::kSphere:
      return "sphere";
  }
  return "?";
}

double DistanceToRect(const Pose2& centre, double length_m, double width_m,
                      const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - centre.position();
  const double c = std::cos(centre.yaw_rad), s = std::sin(centre.yaw_rad);
  const double u = std::abs(c * d.x() + s * d.y()) - 0.5 * length_m;
  const double v = std::abs(-s * d.x() + c * d.y()) - 0.5 * width_m;
  return std::hypot(std::max(u, 0.0), std::max(v, 0.0));
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

int RoomAt(const SceneSpec& spec, const Eigen::Vector2d& p) {
  for (std::size_t i = 0; i < spec.rooms.size(); ++i) {
    if (spec.rooms[i].rect.Contains(p)) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace seekbench::scenes
