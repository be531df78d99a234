#pragma once
/// Plane geometry every folder shares: segments (walls, paths, laser lines, arm links) and
/// oriented rectangles (tables, furniture, hazards). Pure functions over Eigen values; the
/// frame is the caller's, the same for every argument.

#include <Eigen/Core>
#include <algorithm>

#include "core/types.h"

namespace seekbench {

/// The point of segment a-b closest to p (a when the segment has no length). Vec is a fixed
/// Eigen vector, 2D or 3D.
template <class Vec>
Vec ClosestPointOnSegment(const Vec& p, const Vec& a, const Vec& b) {
  const Vec ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return a + t * ab;
}

/// Distance (m) from p to the segment a-b.
template <class Vec>
double DistanceToSegment(const Vec& p, const Vec& a, const Vec& b) {
  return (ClosestPointOnSegment(p, a, b) - p).norm();
}

/// Whether segments a-b and c-d cross or touch.
bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d);

/// p in the frame of a rectangle centred at `centre`: x along its heading (its length), y
/// across (its width).
Eigen::Vector2d InRectFrame(const Pose2& centre, const Eigen::Vector2d& p);

/// Whether p lies in the oriented rectangle (centre, yaw, full length and width) grown by
/// margin_m on every side (its edge included).
bool InRect(const Pose2& centre, double length_m, double width_m, const Eigen::Vector2d& p,
            double margin_m = 0.0);

/// Distance (m) from p to the oriented rectangle; 0 inside.
double DistanceToRect(const Pose2& centre, double length_m, double width_m,
                      const Eigen::Vector2d& p);

}  // namespace seekbench
