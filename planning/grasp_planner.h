#pragma once
/// Grasp planning for the 4-DOF arm (thesis ch. 6 and 7: grasping what the robot recognized).
/// Grasp sites come from the object's surface points, seen and completed (grasp_synthesis.h):
/// top, angled and side grasps, on any part the fingers fit. Without a wrist roll the fingers
/// close across the shoulder's yaw direction, so each site's heading fixes where the base
/// stands: behind the site along its heading, free on the occupancy grid, the pre-grasp, grasp
/// and lift in the arm's reach. Candidates are ranked by travel, the site's cost (width, offset,
/// pitch) and the arm's manipulability at the grasp (eq. 4). The planner also gives the arm's
/// joint waypoints for a chosen site and pose.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "perception/tabletop.h"
#include "planning/grasp_synthesis.h"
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
  /// The object's points as seen (downsampled), and the completed shape's surface; both empty
  /// for an object known only by its box.
  std::vector<Eigen::Vector3d> points_W, completed_W;
  std::optional<Eigen::Vector3d> camera_W;  // where it was seen from

  double plane_height_m() const { return top_z_m - height_m; }
  /// The points grasps are synthesized on: seen and completed, or the box's surface.
  std::vector<Eigen::Vector3d> SurfacePoints(double step_m) const;

  /// A segmented object standing on a plane at `plane_height_m`, its points downsampled to
  /// `voxel_m`.
  static GraspTarget Of(const perception::ObjectCandidate& o, double plane_height_m,
                        const std::optional<Eigen::Vector3d>& camera_W = std::nullopt,
                        double voxel_m = 0.005);
};

/// Completes `target`'s seen points (perception::CompleteShape, the normal pairs from `rng`)
/// where the camera it was seen from is known, and keeps the best shape's surface in
/// completed_W if its residual is at most `max_residual_m`. Returns the shape's method name and
/// residual ("" if none was kept).
std::string CompleteTarget(GraspTarget* target, double max_residual_m, Rng* rng);

struct GraspParams {
  double standoff_min_m{0.36};  // base centre to the object's centre
  double standoff_max_m{0.80};
  double standoff_step_m{0.05};
  int directions{24};
  double base_clearance_m{0.02};  // between the base and the map's furniture, at least
  /// The grasp must stay in reach with the base this much farther back (arrival tolerance
  /// and the object's fresh position from the look before the grasp).
  double reach_margin_m{0.03};
  double finger_clearance_m{0.008};  // each side, between an open finger and the object
  double pregrasp_m{0.10};           // finger tips back along the approach before moving in
  double cartesian_step_m{0.02};     // between the joint waypoints of the way in and the lift
  double lift_above_m{0.15};         // after closing, straight up
  double depth_fraction{0.6};        // of the slab's depth along the approach, at most max_depth_m
  double max_depth_m{0.05};
  double past_widest_m{0.015};      // the finger tips beyond the slab's widest part, if they fit
  double min_depth_m{0.006};        // a grasp the table keeps shallower than this is none
  double table_clearance_m{0.007};  // the open fingers and the palm above the supporting plane
  // Synthesis (grasp_synthesis.h).
  int pitches{3};                      // approach pitches from pi/2 (top) down to min_pitch_rad
  double min_pitch_rad{0.0};           // 0: horizontal, a side grasp
  double slab_step_m{0.01};            // between the slabs the fingers are tried on
  double robust_heading_rad{0.05};     // a site holds from this either side of its heading too
  int min_contact_points{5};           // between the finger faces
  double min_width_m{0.008};           // the contact across the fingers, at least
  int tolerated_points{2};             // in the hand's way, as depth noise
  double max_contact_slope{0.6};       // the friction cone's tangent, less the points' noise
  double widening_tolerance_m{0.006};  // a side grasp's slab wider past the tips than this: none
  double voxel_m{0.005};               // the object's points, downsampled
  double completion_max_residual_m{0.008};  // a completed shape fitting worse is not used
  double object_cell_m{0.01};      // the object's octree cells, the arm kept off them
  double arm_check_step_rad{0.02};  // the way in checked at this joint step
  // Ranking: metres of travel each is worth.
  double width_weight_per_m{20.0};      // per m of width across the fingers
  double offset_weight_per_m{4.0};      // per m of the contact from the object's centre
  double side_cost_m{0.3};              // a side grasp's cost over a top grasp's (linear in pitch)
  double manipulability_weight_m{0.3};  // per unit of manipulability, relative to the arm's scale
  // Arms that turn their fingers (robots::ArmKind: the 5-DOF's top grasps, any 7-DOF grasp):
  // the base may also stand off the grasp's heading, base_bearings each side this far apart.
  int base_bearings{2};
  double base_bearing_step_rad{0.5};
  // The 7-DOF's elbow swivel (robots::ArmInverseKinematics' theta): elbow_angles from
  // -elbow_angle_max_rad to +elbow_angle_max_rad, the most manipulable at the grasp whose way
  // in and lift are in reach.
  int elbow_angles{7};
  double elbow_angle_max_rad{1.2};
  /// Along a way in or a lift, no joint of an arm with rolls turns more than this between
  /// waypoints (a wrist flipping to its other solution).
  double max_waypoint_step_rad{0.5};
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
    a->Visit("pregrasp_m", &pregrasp_m, 0.0, 1.0);
    a->Visit("cartesian_step_m", &cartesian_step_m, 0.001, 1.0);
    a->Visit("lift_above_m", &lift_above_m, 0.0, 1.5);
    a->Visit("depth_fraction", &depth_fraction, 0.05, 1.0);
    a->Visit("max_depth_m", &max_depth_m, 0.0, 1.0);
    a->Visit("past_widest_m", &past_widest_m, 0.0, 1.0);
    a->Visit("min_depth_m", &min_depth_m, 0.0, 1.0);
    a->Visit("table_clearance_m", &table_clearance_m, 0.0, 1.0);
    a->Visit("pitches", &pitches, 1, 19);
    a->Visit("min_pitch_rad", &min_pitch_rad, 0.0, 1.5707963267948966);
    a->Visit("slab_step_m", &slab_step_m, 0.001, 0.2);
    a->Visit("robust_heading_rad", &robust_heading_rad, 0.0, 0.5);
    a->Visit("min_contact_points", &min_contact_points, 1, 10000);
    a->Visit("min_width_m", &min_width_m, 0.0, 1.0);
    a->Visit("tolerated_points", &tolerated_points, 0, 10000);
    a->Visit("max_contact_slope", &max_contact_slope, 0.0, 100.0);
    a->Visit("widening_tolerance_m", &widening_tolerance_m, 0.0, 1.0);
    a->Visit("voxel_m", &voxel_m, 0.001, 0.1);
    a->Visit("completion_max_residual_m", &completion_max_residual_m, 0.0, 1.0);
    a->Visit("object_cell_m", &object_cell_m, 0.002, 0.2);
    a->Visit("arm_check_step_rad", &arm_check_step_rad, 0.001, 0.5);
    a->Visit("width_weight_per_m", &width_weight_per_m, 0.0, 200.0);
    a->Visit("offset_weight_per_m", &offset_weight_per_m, 0.0, 200.0);
    a->Visit("side_cost_m", &side_cost_m, 0.0, 100.0);
    a->Visit("manipulability_weight_m", &manipulability_weight_m, 0.0, 100.0);
    a->Visit("base_bearings", &base_bearings, 0, 8);
    a->Visit("base_bearing_step_rad", &base_bearing_step_rad, 0.0, 1.5707963267948966);
    a->Visit("elbow_angles", &elbow_angles, 1, 61);
    a->Visit("elbow_angle_max_rad", &elbow_angle_max_rad, 0.0, 3.0);
    a->Visit("max_waypoint_step_rad", &max_waypoint_step_rad, 0.01, 3.2);
  }
};

struct GraspCandidate {
  GraspSite site;
  Pose2 base;                // where the base stands, facing the site
  double manipulability{0};  // at the grasp, relative to the arm's scale (ArmManipulabilityScale)
  double travel_m{0};        // straight-line distance from the robot
  double cost{0};
};

struct GraspPlan {
  std::vector<GraspCandidate> candidates;  // best first
  std::string reason;                      // why there are none
  bool ungraspable{false};                 // no site fits the object at all
};

/// @param any_width the magic grasp (planning/privileged.h): sites the object is too wide for
/// are kept.
GraspPlan PlanGrasps(const GraspTarget& target, const OccupancyGrid& grid,
                     const robots::ShellyParams& robot, const Eigen::Vector2d& robot_xy,
                     const GraspParams& params, bool any_width = false);

/// The widest object the open fingers take, with finger_clearance_m each side.
double GripperOpening(const robots::ShellyParams& robot, const GraspParams& params);

/// The scale GraspCandidate::manipulability is measured in: l1 l2 (l1 + l2 + hand), the order of
/// the arm's manipulability (robots::ArmManipulability) from its lengths.
double ArmManipulabilityScale(const robots::ShellyParams& robot);

/// Joint waypoints of a grasp from base pose `base`: pre-grasp back along the approach, the
/// grasp, and the lift straight up, with the straight lines between them in joint waypoints
/// every cartesian_step_m (joint interpolation alone would bow the way in). Not ok if one is
/// out of reach. The 4-DOF arm closes its fingers across its heading to the grasp, as does the
/// 5-DOF (rolls at 0) but for top grasps; where the arm turns its fingers (TurnsFingersFor) it
/// takes the site's own gripper frame (or the same turned half a turn about the approach: the
/// fingers are alike), the 7-DOF with the most manipulable elbow swivel.
struct GraspWaypoints {
  robots::ArmQ pregrasp{}, grasp{}, lift{};
  std::vector<robots::ArmQ> way_in, way_up;  // pregrasp..grasp, grasp..lift
  bool ok{false};
};
GraspWaypoints GraspArmWaypoints(const GraspSite& site, const Pose2& base,
                                 const robots::ShellyParams& robot, const GraspParams& params);
/// Whether `site` is in reach from `base`, and still from reach_margin_m farther back (the base's
/// arrival tolerance); its waypoints from `base` if so, else not ok.
GraspWaypoints ReachableGrasp(const GraspSite& site, const Pose2& base,
                              const robots::ShellyParams& robot, const GraspParams& params);
/// Whether the arm can take `site` from a base standing off its heading (a roll turns the
/// fingers about the approach: the 5-DOF's top grasps, every grasp of the 7-DOF).
bool TurnsFingersFor(const robots::ShellyParams& robot, const GraspSite& site);
/// The heading from the shoulder of a base at `base` to `p_W`: the approach heading a grasp
/// there has (the 4-DOF's fingers close across it).
double ShoulderHeading(const robots::ShellyParams& robot, const Pose2& base,
                       const Eigen::Vector3d& p_W);

/// The arm high in front of the torso, pointing down: between the folded pose and a grasp,
/// and, holding an object, while driving (`forward_m` from the base centre, at `height_m`).
robots::ArmQ ArmReadyPose(const robots::ShellyParams& robot, double forward_m = 0.26,
                          double height_m = 1.22);
/// The folded arm swung aside to the shoulder's limit, out of the head camera's view (the look
/// before a grasp, and where the arm's planned way to the grasp begins).
robots::ArmQ ArmAsidePose(const robots::ShellyParams& robot);

}  // namespace seekbench::planning
