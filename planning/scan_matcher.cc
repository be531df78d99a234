#include "planning/scan_matcher.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/geometry2d.h"

namespace seekbench::planning {
namespace {

void AddRect(const Pose2& c, double l, double w, std::vector<Segment2>* out) {
  const Eigen::Rotation2Dd R(c.yaw_rad);
  const Eigen::Vector2d p[4] = {c.position() + R * Eigen::Vector2d(-0.5 * l, -0.5 * w),
                                c.position() + R * Eigen::Vector2d(0.5 * l, -0.5 * w),
                                c.position() + R * Eigen::Vector2d(0.5 * l, 0.5 * w),
                                c.position() + R * Eigen::Vector2d(-0.5 * l, 0.5 * w)};
  for (int i = 0; i < 4; ++i) out->push_back({p[i], p[(i + 1) % 4]});
}

// Distance from p to segment s, the closest point's line normal (unit) and the foot.
double Closest(const Eigen::Vector2d& p, const Segment2& s, Eigen::Vector2d* normal,
               Eigen::Vector2d* foot) {
  const Eigen::Vector2d ab = s.second - s.first;
  *foot = ClosestPointOnSegment(p, s.first, s.second);
  *normal = Eigen::Vector2d(-ab.y(), ab.x()).normalized();
  return (p - *foot).norm();
}

}  // namespace

std::vector<Segment2> LaserMapSegments(const PriorMap& map) {
  std::vector<Segment2> out;
  for (const auto& w : map.walls) {
    const Eigen::Vector2d d = w.b - w.a;
    if (d.norm() < 1e-9) continue;
    const Pose2 c{0.5 * (w.a.x() + w.b.x()), 0.5 * (w.a.y() + w.b.y()), std::atan2(d.y(), d.x())};
    AddRect(c, d.norm() + w.thickness_m, w.thickness_m, &out);
  }
  for (const auto& o : map.obstacles) AddRect(o.pose, o.length_m, o.width_m, &out);
  return out;
}

ScanMatchResult MatchScan(const LaserScan& scan, const Eigen::Isometry3d& X_BL, const Pose2& guess,
                          const std::vector<Segment2>& segments, const ScanMatchParams& params) {
  if (segments.empty()) throw std::invalid_argument("MatchScan: the map has no segments");
  // Beam end points in the base frame.
  std::vector<Eigen::Vector2d> pts_B;
  for (std::size_t i = 0; i < scan.ranges_m.size(); i += std::max(1, params.stride)) {
    const double r = scan.ranges_m[i];
    if (!(r > 0.05) || r >= scan.range_max_m - 1e-6) continue;
    const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    const Eigen::Vector3d p_L(r * std::cos(a), r * std::sin(a), 0.0);
    pts_B.push_back((X_BL * p_L).head<2>());
  }
  ScanMatchResult res;
  res.pose = guess;
  Pose2 x = guess;
  int inliers = 0;
  double rms = 0;
  for (int it = 0; it < params.iterations; ++it) {
    const Eigen::Rotation2Dd R(x.yaw_rad);
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    inliers = 0;
    double sum2 = 0;
    for (const auto& pb : pts_B) {
      const Eigen::Vector2d rp = R * pb;
      const Eigen::Vector2d p = x.position() + rp;
      double best = std::numeric_limits<double>::infinity();
      Eigen::Vector2d n, foot, bn = Eigen::Vector2d::Zero(), bfoot = Eigen::Vector2d::Zero();
      for (const auto& s : segments) {
        const double d = Closest(p, s, &n, &foot);
        if (d < best) {
          best = d;
          bn = n;
          bfoot = foot;
        }
      }
      if (best > params.max_correspondence_m) continue;
      const double r = bn.dot(p - bfoot);
      const Eigen::Vector3d J(bn.x(), bn.y(), bn.dot(Eigen::Vector2d(-rp.y(), rp.x())));
      const double w = std::abs(r) <= params.huber_m ? 1.0 : params.huber_m / std::abs(r);
      H += w * J * J.transpose();
      g += w * J * r;
      sum2 += r * r;
      ++inliers;
    }
    if (inliers < params.min_inliers) break;
    rms = std::sqrt(sum2 / inliers);
    const Eigen::Vector3d dx = H.ldlt().solve(-g);
    if (!dx.allFinite()) break;
    x.x_m += dx.x();
    x.y_m += dx.y();
    x.yaw_rad = WrapAngle(x.yaw_rad + dx.z());
    if (dx.head<2>().norm() < 1e-5 && std::abs(dx.z()) < 1e-6) break;
  }
  res.inliers = inliers;
  res.rms_m = rms;
  if (inliers < params.min_inliers) {
    res.reason = "too few points near the map (" + std::to_string(inliers) + ")";
  } else if (rms > params.max_rms_m) {
    res.reason = "poor fit (rms " + std::to_string(rms) + " m)";
  } else {
    res.ok = true;
    res.pose = x;
  }
  return res;
}

}  // namespace seekbench::planning
