#pragma once
/// Grasp planning for the 4-DOF arm (thesis ch. 7: grasping what the robot recognized): top
/// grasps only, since without a wrist roll the fingers close across the shoulder's yaw
/// direction and the base's heading chooses that direction. For a segmented object (its
/// footprint box, height and top) the planner ranks base poses around it: free on the
/// occupancy grid, in the arm's reach for pre-grasp, grasp and lift, with the object's
/// width across the fingers inside the gripper's opening; narrowest and nearest first. It
/// also gives the arm's joint waypoints for a chosen pose.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/types.h"
#include "perception/tabletop.h"
#include "planning/occupancy_grid.h"
#include "robots/shelly.h"

namespace seekbench::planning {

/// What perception measured of the object to grasp, in W.
struct GraspTarget {
  Eigen::Vector3d centroid_W{0, 0, 0};
  Eigen::Vector2d footprint_m{0.05, 0.05};  // major >= minor
  double yaw_rad{0};                        // of the major axis
  double top_z_m{0.8};
  double height_m{0.1};  // above the supporting plane

  /// A segmented object standing on a plane at `plane_height_m`.
  static GraspTarget Of(const perception::ObjectCandidate& o, double plane_height_m) {
    return {o.centroid_W, o.extent_m.head<2>(), o.yaw_rad, plane_height_m + o.extent_m.z(),
            o.extent_m.z()};
  }
};

struct GraspParams {
  double standoff_min_m{0.36};  // base centre to the object's centre
  double standoff_max_m{0.66};
  double standoff_step_m{0.05};
  int directions{24};
  double base_clearance_m{0.02};  // between the base and the map's furniture, at least
  /// The grasp must stay in reach with the base this much farther back (arrival tolerance
  /// and the object's fresh position from the look before the grasp).
  double reach_margin_m{0.03};
  double finger_clearance_m{0.008};  // each side, between an open finger and the object
  double pregrasp_above_m{0.10};     // finger tips above the object's top before descending
  double lift_above_m{0.15};         // after closing, above where the top was
  double depth_fraction{0.6};        // of the height, at most max_depth_m, below the top
  double max_depth_m{0.05};
  double table_clearance_m{0.007};  // finger tips above the supporting plane
  double width_weight_per_m{20.0};  // cost: m of travel one m of width is worth
  /// Every tunable with its range (core/params.h).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("standoff_min_m", &standoff_min_m, 0.0, 3.6);
    a->Visit("standoff_max_m", &standoff_max_m, 0.0, 6.6);
    a->Visit("standoff_step_m", &standoff_step_m, 0.001, 1.0);
    a->Visit("directions", &directions, 4, 360);
    a->Visit("base_clearance_m", &base_clearance_m, 0.0, 1.0);
    a->Visit("reach_margin_m", &reach_margin_m, 0.0, 1.0);
    a->Visit("finger_clearance_m", &finger_clearance_m, 0.0, 1.0);
    a->Visit("pregrasp_above_m", &pregrasp_above_m, 0.0, 1.0);
    a->Visit("lift_above_m", &lift_above_m, 0.0, 1.5);
    a->Visit("depth_fraction", &depth_fraction, 0.05, 1.0);
    a->Visit("max_depth_m", &max_depth_m, 0.0, 1.0);
    a->Visit("table_clearance_m", &table_clearance_m, 0.0, 1.0);
    a->Visit("width_weight_per_m", &width_weight_per_m, 0.0, 200.0);
  }
};

struct GraspCandidate {
  Pose2 base;          // where the base stands, facing the object
  double width_m{0};   // the object across the fingers
  double travel_m{0};  // straight-line distance from the robot
  double cost{0};
};

struct GraspPlan {
  std::vector<GraspCandidate> candidates;  // best first
  std::string reason;                      // why there are none
};

/// @param any_width the magic grasp (planning/privileged.h): directions the object is too wide
/// for are kept.
GraspPlan PlanGrasps(const GraspTarget& target, const OccupancyGrid& grid,
                     const robots::ShellyParams& robot, const Eigen::Vector2d& robot_xy,
                     const GraspParams& params, bool any_width = false);

/// The widest object the open fingers take, with finger_clearance_m each side.
double GripperOpening(const robots::ShellyParams& robot, const GraspParams& params);

/// The object's width across fingers that close along the horizontal direction `closing`.
double WidthAcross(const GraspTarget& target, const Eigen::Vector2d& closing);

/// Joint waypoints of a grasp from base pose `base`: pre-grasp above the object, the grasp,
/// and the lift. Empty if one is out of reach.
struct GraspWaypoints {
  std::array<double, 4> pregrasp{}, grasp{}, lift{};
  bool ok{false};
};
GraspWaypoints GraspArmWaypoints(const GraspTarget& target, const Pose2& base,
                                 const robots::ShellyParams& robot, const GraspParams& params);

/// The arm high in front of the torso, pointing down: between the folded pose and a grasp,
/// and, holding an object, while driving (`forward_m` from the base centre, at `height_m`).
std::array<double, 4> ArmReadyPose(const robots::ShellyParams& robot, double forward_m = 0.26,
                                   double height_m = 1.22);
/// The folded arm swung aside to the shoulder's limit, out of the head camera's view (the look
/// before a grasp, and where the arm's planned way to the grasp begins).
std::array<double, 4> ArmAsidePose(const robots::ShellyParams& robot);

}  // namespace seekbench::planning
