#include "core/geometry2d.h"

#include <cmath>

namespace seekbench {

Eigen::Vector2d InRectFrame(const Pose2& centre, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - centre.position();
  const double c = std::cos(centre.yaw_rad), s = std::sin(centre.yaw_rad);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

bool InRect(const Pose2& centre, double length_m, double width_m, const Eigen::Vector2d& p,
            double margin_m) {
  const Eigen::Vector2d uv = InRectFrame(centre, p);
  return std::abs(uv.x()) <= 0.5 * length_m + margin_m &&
         std::abs(uv.y()) <= 0.5 * width_m + margin_m;
}

double DistanceToRect(const Pose2& centre, double length_m, double width_m,
                      const Eigen::Vector2d& p) {
  const Eigen::Vector2d uv = InRectFrame(centre, p);
  const double u = std::abs(uv.x()) - 0.5 * length_m;
  const double v = std::abs(uv.y()) - 0.5 * width_m;
  return std::hypot(std::max(u, 0.0), std::max(v, 0.0));
}

}  // namespace seekbench
