#pragma once
/// Grasp synthesis on an object's surface points (thesis ch. 6: grasps chosen on the completed
/// shape). A grasp of the parallel gripper is its frame G at the finger tips: x along the
/// approach, heading `azimuth_rad` and pitched `pitch_rad` below the horizontal (pi/2: a top
/// grasp, 0: a side grasp), y the fingers' closing axis (horizontal: Shelly's arm has no wrist
/// roll), z = x cross y. The fingers straddle a slab of the object, |z - v| within their half
/// height; the tips go `depth` beyond where the approach first meets the slab. The grasp holds
/// when
///  - the contact, the slab's points between the finger faces (x within finger_length_m of the
///    tips), are at least min_contact_points over both halves of the fingers' height and span
///    from min_width_m to the gripper's opening; their
///    extremes across the fingers tilt along the finger face by at most max_contact_slope (the
///    contact normals inside the friction cone: not a box's corner);
///  - approaching from the side, the slab is no wider past the tips than between them (or the
///    closing fingers squeeze the object away; from above, that push goes into the table);
///  - the hand's way in is free: no point within the palm's extent behind the fingers, swept
///    back along the approach (tolerated_points allows for depth noise);
///  - the open fingers' lowest corner stays table_clearance_m above the table, the tips going
///    less deep if need be, never less than min_depth_m.
/// A site is kept only if it holds from robust_heading_rad either side too (the base never stops
/// exactly). Sites are ranked by width, the contact's offset from the object's centre (its lever on
/// the hold) and pitch; the base pose, reach and manipulability come after (grasp_planner.h).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "robots/shelly.h"

namespace seekbench::planning {

struct GraspParams;

struct GraspSite {
  Eigen::Vector3d tip_W{0, 0, 0};  // the gripper frame's origin at the grasp
  double azimuth_rad{0};           // of the approach, in W
  double pitch_rad{M_PI / 2};      // of the approach below the horizontal
  double width_m{0};               // the contact's extent across the fingers
  double offset_m{0};              // the contact's centre from the object's centre
  int contacts{0};                 // points between the finger faces
  double cost{0};                  // the site's share of a candidate's cost (grasp_planner.h)

  /// The gripper frame at the grasp, in W.
  Eigen::Isometry3d X_WG() const;
  /// The approach direction (G's x) in W.
  Eigen::Vector3d Approach() const;
};

/// The gripper frame's rotation for an approach heading `azimuth_rad`, pitched `pitch_rad`.
Eigen::Matrix3d GripperRotation(double azimuth_rad, double pitch_rad);

/// Why sites were rejected, counted (SynthesizeGrasps' report).
struct GraspRejections {
  int fragile{0}, too_wide{0}, no_contact{0}, slips{0}, short_of_widest{0}, hand_collides{0},
      too_low{0};
  std::string Describe() const;
};

/// The grasp approaching along (azimuth, pitch) on the slab at `v_m`, or none (the reason is
/// counted in `why`). `centre_W` is the object's centre, `table_z_m` its supporting plane.
std::optional<GraspSite> EvaluateGrasp(const std::vector<Eigen::Vector3d>& points_W,
                                       const Eigen::Vector3d& centre_W, double table_z_m,
                                       double azimuth_rad, double pitch_rad, double v_m,
                                       const robots::ShellyParams& robot, const GraspParams& params,
                                       bool any_width, GraspRejections* why);

/// Every (heading, pitch, slab) grasp on `points_W`, the best site of each heading and pitch,
/// best (least cost) first. `any_width` (the magic grasp) waives the opening.
std::vector<GraspSite> SynthesizeGrasps(const std::vector<Eigen::Vector3d>& points_W,
                                        const Eigen::Vector3d& centre_W, double table_z_m,
                                        const robots::ShellyParams& robot,
                                        const GraspParams& params, bool any_width,
                                        GraspRejections* why);

/// The same grasp seen from a slightly different heading (the base where it stopped): the slab
/// through the same tip, re-evaluated.
std::optional<GraspSite> ReevaluateGrasp(const GraspSite& site,
                                         const std::vector<Eigen::Vector3d>& points_W,
                                         const Eigen::Vector3d& centre_W, double table_z_m,
                                         double azimuth_rad, const robots::ShellyParams& robot,
                                         const GraspParams& params, bool any_width,
                                         GraspRejections* why);

/// The eight corners of the axis-aligned box from `lo` to `hi`.
std::array<Eigen::Vector3d, 8> BoxCorners(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/// Points on a box's surface every `step_m`: an object known only by its box (ground-truth
/// segmentation gives no points).
std::vector<Eigen::Vector3d> BoxSurfacePoints(const Eigen::Vector3d& centre_W,
                                              const Eigen::Vector3d& size_m, double yaw_rad,
                                              double step_m);

/// One point per `voxel_m` cube (the first in scan order), in the input's order.
std::vector<Eigen::Vector3d> VoxelDownsample(const std::vector<Eigen::Vector3d>& points,
                                             double voxel_m);

}  // namespace seekbench::planning
