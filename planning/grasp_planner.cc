#include "planning/grasp_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "perception/shape_completion.h"
#include "planning/arm_collision.h"

namespace seekbench::planning {

GraspTarget GraspTarget::Of(const perception::ObjectCandidate& o, double plane_height_m,
                            const std::optional<Eigen::Vector3d>& camera_W, double voxel_m) {
  GraspTarget t;
  t.centroid_W = o.centroid_W;
  t.footprint_m = o.extent_m.head<2>();
  t.yaw_rad = o.yaw_rad;
  t.top_z_m = plane_height_m + o.extent_m.z();
  t.height_m = o.extent_m.z();
  std::vector<Eigen::Vector3d> points;
  points.reserve(o.points_W.size());
  for (const auto& p : o.points_W) points.push_back(p.cast<double>());
  t.points_W = VoxelDownsample(points, voxel_m);
  t.camera_W = camera_W;
  return t;
}

std::vector<Eigen::Vector3d> GraspTarget::SurfacePoints(double step_m) const {
  if (points_W.empty() && completed_W.empty()) {
    return BoxSurfacePoints(centroid_W, Eigen::Vector3d(footprint_m.x(), footprint_m.y(), height_m),
                            yaw_rad, step_m);
  }
  std::vector<Eigen::Vector3d> all = points_W;
  all.insert(all.end(), completed_W.begin(), completed_W.end());
  return all;
}

std::string CompleteTarget(GraspTarget* target, double max_residual_m, Rng* rng) {
  target->completed_W.clear();
  if (!target->camera_W || target->points_W.size() < 10) return "";
  const auto shapes =
      perception::CompleteShape(target->points_W, target->plane_height_m(), *target->camera_W,
                                perception::ShapeCompletionParams{}, rng);
  if (shapes.empty() || shapes.front().residual_m > max_residual_m) return "";
  target->completed_W = shapes.front().points_W;
  std::ostringstream s;
  s.precision(3);
  s << perception::CompletionMethodName(shapes.front().method) << ", residual "
    << 1000 * shapes.front().residual_m << " mm";
  return s.str();
}

double GripperOpening(const robots::ShellyParams& robot, const GraspParams& params) {
  const double finger_thickness = 2 * robot.finger_half_m.y();
  return 2 * robot.gripper_max_m - finger_thickness - 2 * params.finger_clearance_m;
}

double ArmManipulabilityScale(const robots::ShellyParams& robot) {
  return robot.upper_arm_m * robot.forearm_m * (robot.upper_arm_m + robot.forearm_m + robot.hand_m);
}

double ShoulderHeading(const robots::ShellyParams& robot, const Pose2& base,
                       const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d shoulder_W = base.ToIsometry() * robot.arm_mount_B;
  return std::atan2(p_W.y() - shoulder_W.y(), p_W.x() - shoulder_W.x());
}

bool TurnsFingersFor(const robots::ShellyParams& robot, const GraspSite& site) {
  return robot.arm == robots::ArmKind::k7Dof ||
         (robot.arm == robots::ArmKind::k5Dof && std::abs(site.pitch_rad - M_PI / 2) < 1e-6);
}

namespace {

// A grasp's waypoints with the joint angles `ik` gives each finger-tip point: the way in from
// the pre-grasp along the approach and the lift straight up, each a straight line in joint
// waypoints every cartesian_step_m, both ends included; not ok if a point is out of reach or a
// joint turns more than `max_step_rad` between waypoints.
template <class Ik>
GraspWaypoints WaypointsAlong(const GraspSite& site, const GraspParams& params, double max_step_rad,
                              Ik ik) {
  auto line = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  std::vector<robots::ArmQ>* out) {
    const int n =
        std::max(1, static_cast<int>(std::ceil((b - a).norm() / params.cartesian_step_m)));
    for (int i = 0; i <= n; ++i) {
      const auto q = ik(a + (b - a) * (static_cast<double>(i) / n));
      if (!q) return false;
      if (!out->empty() && (*q - out->back()).cwiseAbs().maxCoeff() > max_step_rad) return false;
      out->push_back(*q);
    }
    return true;
  };
  GraspWaypoints w;
  const Eigen::Vector3d lift = site.tip_W + Eigen::Vector3d(0, 0, params.lift_above_m);
  if (!line(site.tip_W - params.pregrasp_m * site.Approach(), site.tip_W, &w.way_in) ||
      !line(site.tip_W, lift, &w.way_up)) {
    return GraspWaypoints{};
  }
  w.pregrasp = w.way_in.front();
  w.grasp = w.way_in.back();
  w.lift = w.way_up.back();
  w.ok = true;
  return w;
}

// The arms with rolls: the site's own gripper frame (or turned half a turn about the approach),
// the 7-DOF's elbow swivel the most manipulable at the grasp that keeps the way in and the lift
// in reach, without a joint jumping between waypoints.
GraspWaypoints RollingArmWaypoints(const GraspSite& site, const Pose2& base,
                                   const robots::ShellyParams& robot, const GraspParams& params) {
  const Eigen::Isometry3d X_BW = base.ToIsometry().inverse();
  const Eigen::Matrix3d R_BG = X_BW.linear() * site.X_WG().linear();
  const Eigen::Matrix3d turned =
      R_BG * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  auto ik = [&](const Eigen::Matrix3d& R, const Eigen::Vector3d& p_W, double theta) {
    Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();
    X_BG.linear() = R;
    X_BG.translation() = X_BW * p_W;
    return robots::ArmInverseKinematics(robot, X_BG, theta);
  };
  // The ways to try, the most manipulable at the grasp first.
  struct Way {
    const Eigen::Matrix3d* R;
    double theta, manipulability;
  };
  std::vector<Way> ways;
  const int n = robot.arm == robots::ArmKind::k7Dof ? params.elbow_angles : 1;
  for (const Eigen::Matrix3d* R : {&R_BG, &turned}) {
    for (int k = 0; k < n; ++k) {
      const double theta = n == 1 ? 0.0 : params.elbow_angle_max_rad * (2.0 * k / (n - 1) - 1.0);
      if (const auto q = ik(*R, site.tip_W, theta)) {
        ways.push_back({R, theta, robots::ArmManipulability(robot, *q)});
      }
    }
  }
  std::stable_sort(ways.begin(), ways.end(),
                   [](const Way& a, const Way& b) { return a.manipulability > b.manipulability; });
  for (const Way& way : ways) {
    const GraspWaypoints w =
        WaypointsAlong(site, params, params.max_waypoint_step_rad,
                       [&](const Eigen::Vector3d& p_W) { return ik(*way.R, p_W, way.theta); });
    if (w.ok) return w;
  }
  return GraspWaypoints{};
}

}  // namespace

GraspWaypoints GraspArmWaypoints(const GraspSite& site, const Pose2& base,
                                 const robots::ShellyParams& robot, const GraspParams& params) {
  if (TurnsFingersFor(robot, site)) return RollingArmWaypoints(site, base, robot, params);
  // The fingers close across the shoulder's heading to each point: any step between waypoints.
  const Eigen::Isometry3d X_BW = base.ToIsometry().inverse();
  return WaypointsAlong(site, params, std::numeric_limits<double>::infinity(),
                        [&](const Eigen::Vector3d& p_W) {
                          return robots::ArmInverseKinematics(robot, X_BW * p_W, site.pitch_rad);
                        });
}

GraspWaypoints ReachableGrasp(const GraspSite& site, const Pose2& base,
                              const robots::ShellyParams& robot, const GraspParams& params) {
  GraspWaypoints w = GraspArmWaypoints(site, base, robot, params);
  const Eigen::Vector2d back =
      base.position() -
      params.reach_margin_m * Eigen::Vector2d(std::cos(base.yaw_rad), std::sin(base.yaw_rad));
  if (w.ok && !GraspArmWaypoints(site, Pose2{back.x(), back.y(), base.yaw_rad}, robot, params).ok) {
    return GraspWaypoints{};
  }
  return w;
}

robots::ArmQ ArmReadyPose(const robots::ShellyParams& robot, double forward_m, double height_m) {
  const auto q =
      robots::ArmInverseKinematics(robot, Eigen::Vector3d(forward_m, 0, height_m), M_PI / 2);
  return q ? *q : robots::ArmFold(robot);
}

robots::ArmQ ArmAsidePose(const robots::ShellyParams& robot) {
  robots::ArmQ q = robots::ArmFold(robot);
  q[0] = robot.arm_min_rad[0] + 0.1;
  return q;
}

GraspPlan PlanGrasps(const GraspTarget& target, const OccupancyGrid& grid,
                     const robots::ShellyParams& robot, const Eigen::Vector2d& robot_xy,
                     const GraspParams& params, bool any_width) {
  GraspPlan plan;
  GraspRejections rejected;
  std::vector<Eigen::Vector3d> surface = target.SurfacePoints(params.voxel_m);
  const std::vector<GraspSite> sites = SynthesizeGrasps(
      surface, target.centroid_W, target.plane_height_m(), robot, params, any_width, &rejected);
  const double scale = ArmManipulabilityScale(robot);
  int blocked = 0, unreachable = 0, through = 0;
  // The arm behind the hand must stay off the object on the way in (the hand and fingers go to
  // it): its surface in octree cells of object_cell_m (none to build without a site).
  ArmObstacles object;
  if (!sites.empty()) object.points_W = std::move(surface);
  object.octree_resolution_m = params.object_cell_m;
  ArmCollisionChecker arm(robot, Pose2{}, object, 0.0);
  arm.SetGripper(robot.gripper_max_m);
  arm.SetArmOnly(true);
  for (const GraspSite& site : sites) {
    // Where the base may stand: behind the grasp on its heading, and for an arm that turns its
    // fingers, off it too.
    std::vector<double> bearings = {site.azimuth_rad};
    for (int k = 1; TurnsFingersFor(robot, site) && k <= params.base_bearings; ++k) {
      for (double side : {1.0, -1.0}) {
        bearings.push_back(site.azimuth_rad + side * k * params.base_bearing_step_rad);
      }
    }
    for (const double bearing : bearings) {
      const Eigen::Vector2d toward(std::cos(bearing), std::sin(bearing));
      const Eigen::Vector2d tip = site.tip_W.head<2>();
      for (double r = params.standoff_min_m; r <= params.standoff_max_m + 1e-9;
           r += params.standoff_step_m) {
        const Eigen::Vector2d p = tip - r * toward;
        // The cell's clearance, less how far p may lie from the cell's centre.
        const Eigen::Vector2i cell = grid.ToCell(p);
        if (!grid.Free(cell) || grid.Clearance(cell) - M_SQRT1_2 * grid.resolution() <
                                    robot.base_radius_m + params.base_clearance_m) {
          ++blocked;
          continue;
        }
        if (grid.CrossesWall(p, tip)) {
          ++blocked;
          continue;
        }
        const Pose2 base{p.x(), p.y(), bearing};
        const GraspWaypoints w = ReachableGrasp(site, base, robot, params);
        if (!w.ok) {
          ++unreachable;
          continue;
        }
        arm.SetBase(base);
        if (!PathFree(arm, w.way_in, params.arm_check_step_rad)) {
          ++through;
          continue;
        }
        GraspCandidate g;
        g.site = site;
        g.base = base;
        g.travel_m = (p - robot_xy).norm();
        g.manipulability = robots::ArmManipulability(robot, w.grasp) / scale;
        g.cost = g.travel_m + site.cost - params.manipulability_weight_m * g.manipulability;
        plan.candidates.push_back(g);
        break;  // the nearest free standoff for this site and bearing
      }
    }
  }
  std::stable_sort(
      plan.candidates.begin(), plan.candidates.end(),
      [](const GraspCandidate& x, const GraspCandidate& y) { return x.cost < y.cost; });
  if (plan.candidates.empty()) {
    std::ostringstream why;
    const int tried = params.directions * params.pitches;  // the sites' approaches
    if (sites.empty()) {
      plan.ungraspable = true;
      why << "no grasp fits the object from any of " << tried << " approaches ("
          << rejected.Describe() << ")";
    } else {
      why << "no base pose for any of " << sites.size() << " grasps: " << blocked
          << " base poses blocked, " << unreachable << " out of the arm's reach, " << through
          << " with the arm through the object";
    }
    plan.reason = why.str();
  }
  return plan;
}

}  // namespace seekbench::planning
