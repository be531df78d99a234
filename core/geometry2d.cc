#include "core/geometry2d.h"

#include <cmath>

namespace seekbench {

bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  const auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return u.x() * v.y() - u.y() * v.x();
  };
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  // Collinear or touching: an end on the other segment.
  const auto on = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return DistanceToSegment(p, q, r) < 1e-12;
  };
  return on(c, a, b) || on(d, a, b) || on(a, c, d) || on(b, c, d);
}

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
