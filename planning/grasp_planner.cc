#include "planning/grasp_planner.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace seekbench::planning {

double WidthAcross(const GraspTarget& target, const Eigen::Vector2d& closing) {
  const Eigen::Vector2d major(std::cos(target.yaw_rad), std::sin(target.yaw_rad));
  const Eigen::Vector2d c = closing.normalized();
  const double along = std::abs(c.dot(major));
  const double across = std::abs(c.x() * major.y() - c.y() * major.x());
  return target.footprint_m.x() * along + target.footprint_m.y() * across;
}

double GripperOpening(const robots::ShellyParams& robot, const GraspParams& params) {
  constexpr double kFingerThickness = 0.01;  // robots/shelly_mjcf.cc: 2 x 5 mm boxes
  return 2 * robot.gripper_max_m - kFingerThickness - 2 * params.finger_clearance_m;
}

GraspWaypoints GraspArmWaypoints(const GraspTarget& target, const Pose2& base,
                                 const robots::ShellyParams& robot, const GraspParams& params) {
  GraspWaypoints w;
  const double depth = std::min({params.max_depth_m, params.depth_fraction * target.height_m,
                                 std::max(0.0, target.height_m - params.table_clearance_m)});
  const Eigen::Isometry3d X_BW = base.ToIsometry().inverse();
  const Eigen::Vector3d top_W(target.centroid_W.x(), target.centroid_W.y(), target.top_z_m);
  auto ik = [&](double above) {
    return robots::ArmInverseKinematics(robot, X_BW * (top_W + Eigen::Vector3d(0, 0, above)),
                                        M_PI / 2);
  };
  const auto pre = ik(params.pregrasp_above_m), grasp = ik(-depth), lift = ik(params.lift_above_m);
  if (!pre || !grasp || !lift) return w;
  w.pregrasp = *pre;
  w.grasp = *grasp;
  w.lift = *lift;
  w.ok = true;
  return w;
}

std::array<double, 4> ArmReadyPose(const robots::ShellyParams& robot, double forward_m,
                                   double height_m) {
  const auto q =
      robots::ArmInverseKinematics(robot, Eigen::Vector3d(forward_m, 0, height_m), M_PI / 2);
  return q ? *q : robot.arm_fold_rad;
}

std::array<double, 4> ArmAsidePose(const robots::ShellyParams& robot) {
  std::array<double, 4> q = robot.arm_fold_rad;
  q[0] = robot.arm_min_rad[0] + 0.1;
  return q;
}

GraspPlan PlanGrasps(const GraspTarget& target, const OccupancyGrid& grid,
                     const robots::ShellyParams& robot, const Eigen::Vector2d& robot_xy,
                     const GraspParams& params, bool any_width) {
  GraspPlan plan;
  const double opening = GripperOpening(robot, params);
  int blocked = 0, unreachable = 0, too_wide = 0;
  const Eigen::Vector2d c = target.centroid_W.head<2>();
  for (int k = 0; k < params.directions; ++k) {
    const double a = 2 * M_PI * k / params.directions;
    const Eigen::Vector2d toward(std::cos(a), std::sin(a));  // from the base to the object
    const double width = WidthAcross(target, Eigen::Vector2d(-toward.y(), toward.x()));
    if (width > opening && !any_width) {
      ++too_wide;
      continue;
    }
    for (double r = params.standoff_min_m; r <= params.standoff_max_m + 1e-9;
         r += params.standoff_step_m) {
      const Eigen::Vector2d p = c - r * toward;
      // The cell's clearance, less how far p may lie from the cell's centre.
      const Eigen::Vector2i cell = grid.ToCell(p);
      if (!grid.Free(cell) || grid.Clearance(cell) - M_SQRT1_2 * grid.resolution() <
                                  robot.base_radius_m + params.base_clearance_m) {
        ++blocked;
        continue;
      }
      const Pose2 base{p.x(), p.y(), a};
      const Eigen::Vector2d back = p - params.reach_margin_m * toward;
      if (!GraspArmWaypoints(target, base, robot, params).ok ||
          !GraspArmWaypoints(target, Pose2{back.x(), back.y(), a}, robot, params).ok) {
        ++unreachable;
        continue;
      }
      GraspCandidate g;
      g.base = base;
      g.width_m = width;
      g.travel_m = (p - robot_xy).norm();
      g.cost = g.travel_m + params.width_weight_per_m * width;
      plan.candidates.push_back(g);
      break;  // the nearest free standoff in this direction
    }
  }
  std::stable_sort(
      plan.candidates.begin(), plan.candidates.end(),
      [](const GraspCandidate& x, const GraspCandidate& y) { return x.cost < y.cost; });
  if (plan.candidates.empty()) {
    std::ostringstream why;
    why << "no grasp: " << too_wide << " of " << params.directions
        << " directions too wide for the gripper, " << blocked << " base poses blocked, "
        << unreachable << " out of the arm's reach";
    plan.reason = why.str();
  }
  return plan;
}

}  // namespace seekbench::planning
