#pragma once
/// The Shelly-like delivery robot (thesis ch. 1.2): omnidirectional base with a base 2D laser,
/// a 2D laser on a tilting motor, a pan-tilt head with an RGB-D camera and an arm with a
/// parallel gripper: the thesis' 4-DOF arm by default, or the same links with a wrist roll
/// (5-DOF) or with roll joints at the shoulder, elbow and wrist (7-DOF, like ch. 6's LWA3).
/// One parameter struct drives both the MJCF the simulator loads and the kinematic model the
/// agent uses, so the two cannot disagree.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace seekbench::robots {

/// Which arm the robot carries (scenario key robot.arm: "4dof", "5dof", "7dof").
///  - k4Dof: shoulder yaw, shoulder pitch, elbow, wrist pitch (the thesis' Shelly). Without a
///    wrist roll the fingers close across the shoulder's yaw direction.
///  - k5Dof: the same and a wrist roll: the fingers close along any direction across the hand.
///  - k7Dof: shoulder yaw, pitch and upper-arm roll (a spherical shoulder), elbow, forearm
///    roll, wrist pitch and roll (a spherical wrist): any gripper pose in reach, with the elbow
///    free to swivel about the shoulder-wrist line (the redundancy angle of ch. 6).
enum class ArmKind { k4Dof, k5Dof, k7Dof };

/// The arm's joint angles in ArmJoints order (4, 5 or 7 of them; never on the heap).
using ArmQ = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 7, 1>;
inline ArmQ MakeArmQ(std::initializer_list<double> q) {
  ArmQ out(static_cast<Eigen::Index>(q.size()));
  Eigen::Index i = 0;
  for (double v : q) out[i++] = v;
  return out;
}

/// Collision bitmasks shared by everything written to MJCF. Static scenery never pairs with
/// static scenery and the robot never pairs with itself (DESIGN.md: bitmasks are a design
/// decision). Pairing rule: (a.contype & b.conaffinity) || (b.contype & a.conaffinity).
struct CollisionBits {
  static constexpr int kStaticType = 2, kStaticAffinity = 1;
  static constexpr int kObjectType = 1, kObjectAffinity = 7;
  static constexpr int kRobotType = 4, kRobotAffinity = 3;
};

/// Geom groups: the lasers see groups 0 (scenery) and 1 (object visuals), never 2 (robot)
/// or 3 (hidden collision proxies).
struct GeomGroups {
  static constexpr int kScenery = 0, kObjectVisual = 1, kRobot = 2, kCollisionProxy = 3;
};

struct ShellyParams {
  // Base.
  double base_radius_m{0.28};
  double base_height_m{0.30};
  double base_clearance_m{0.02};
  double base_mass_kg{40.0};
  double max_speed_mps{0.6};
  double max_accel_mps2{0.8};
  double max_yaw_rate_radps{1.2};
  double max_yaw_accel_radps2{2.0};
  // Torso and head.
  double torso_top_m{1.15};
  double head_pan_height_m{1.40};
  double camera_forward_m{0.08};
  double camera_up_m{0.05};
  double camera_fovy_rad{45.0 * M_PI / 180.0};
  double head_tilt_min_rad{-0.5};
  double head_tilt_max_rad{1.2};
  double head_pan_limit_rad{2.6};
  // Lasers.
  double base_laser_forward_m{0.22};
  double base_laser_height_m{0.36};
  double tilt_laser_forward_m{0.18};
  double tilt_laser_height_m{1.20};
  double tilt_laser_limit_rad{0.9};
  // Arm: shoulder yaw, shoulder pitch, elbow pitch, wrist pitch (and the rolls of the longer
  // arms, ArmJoints); links along x.
  ArmKind arm{ArmKind::k4Dof};
  Eigen::Vector3d arm_mount_B{0.12, 0.0, 0.95};
  double upper_arm_m{0.28};
  double forearm_m{0.25};
  double hand_m{0.12};
  /// The pose the arm holds while driving (folded against the torso, inside the footprint):
  /// the four yaw and pitch joints; the rolls fold at 0.
  std::array<double, 4> arm_fold_rad{{0.0, 1.7, -3.0, 2.6}};
  double gripper_max_m{0.065};  // each finger from the middle
  /// Each finger's force limit when closing (its position servo saturates there): enough to
  /// hold a 0.5 kg jar by friction without the soft contacts creeping.
  double gripper_force_n{25.0};
  /// The yaw and pitch joints' limits, in the order above (the MJCF's ranges).
  std::array<double, 4> arm_min_rad{{-1.6, -1.9, -3.1, -2.8}};
  std::array<double, 4> arm_max_rad{{1.6, 1.9, 3.1, 2.8}};
  /// Their velocity and acceleration limits, in the order above (the arm planner's timing).
  std::array<double, 4> arm_max_velocity_radps{{0.8, 0.8, 1.0, 1.5}};
  std::array<double, 4> arm_max_accel_radps2{{1.5, 1.5, 2.0, 3.0}};
  /// Every roll joint's range (+-), velocity and acceleration limits.
  double arm_roll_limit_rad{2.9};
  double arm_roll_max_velocity_radps{1.5};
  double arm_roll_max_accel_radps2{3.0};
  /// The fingers span the last finger_length_m of the hand, ending at the gripper frame.
  double finger_length_m{0.06};
  // The arm's collision shapes (the MJCF's geoms, and the agent's arm planner):
  // capsules along the upper arm and forearm, the hand's box starting at the wrist, and each
  // finger's box, half extents.
  double upper_arm_radius_m{0.035};
  double forearm_radius_m{0.03};
  Eigen::Vector3d hand_half_m{0.03, 0.075, 0.02};
  Eigen::Vector3d finger_half_m{0.03, 0.005, 0.015};
  /// The torso's box: half its depth and width; its centre this far ahead of the base's.
  Eigen::Vector2d torso_half_m{0.1, 0.16};
  double torso_forward_m{-0.05};
};

/// The robot as an MJCF <body> (with joints, camera and laser sites), placed at the origin;
/// the base joints base_x, base_y, base_yaw give its planar pose.
std::string ShellyBodyMjcf(const ShellyParams& p);
/// The <actuator> entries (without the enclosing element).
std::string ShellyActuatorMjcf(const ShellyParams& p);
/// The <sensor> entries (without the enclosing element): the finger pads' touch sensors.
std::string ShellySensorMjcf();

/// Names shared with the simulator.
struct ShellyNames {
  static constexpr const char* kCamera = "head_rgbd";
  static constexpr const char* kBaseLaserSite = "base_laser";
  static constexpr const char* kTiltLaserSite = "tilt_laser";
  static constexpr const char* kGripperSite = "gripper";
  /// The finger pads' touch sensors and their sites: "touch_finger_left", "touch_finger_right".
  static constexpr const char* kTouchPrefix = "touch_finger_";
};

/// Optical frame C (x right, y down, z forward) of the head camera in the base frame B.
Eigen::Isometry3d HeadCameraInBase(const ShellyParams& p, double pan_rad, double tilt_rad);
/// Pan and tilt that point the optical axis at `target_B` (a point in the base frame),
/// clamped to the joint limits.
std::array<double, 2> HeadLookAt(const ShellyParams& p, const Eigen::Vector3d& target_B);
/// The base laser frame L (scan in the x-y plane, x forward) in B.
Eigen::Isometry3d BaseLaserInBase(const ShellyParams& p);
/// The tilting laser frame in B at motor angle `tilt_rad` (positive tilts the scan plane down).
Eigen::Isometry3d TiltLaserInBase(const ShellyParams& p, double tilt_rad);

/// One joint of the arm, in chain order.
struct ArmJoint {
  const char* name;
  char axis;    // 'z' (the shoulder's yaw), 'y' (a pitch) or 'x' (a roll about its link)
  int segment;  // where it sits: 0 the shoulder, 1 the elbow (upper_arm_m out), 2 the wrist
  int main;     // its index among the four yaw and pitch joints, or -1 for a roll
};
const char* ArmKindName(ArmKind kind);
/// The arm's joints, shoulder first: the MJCF's joints and actuators, and each ArmQ's order.
const std::vector<ArmJoint>& ArmJoints(ArmKind kind);
inline int ArmDof(const ShellyParams& p) { return static_cast<int>(ArmJoints(p.arm).size()); }
/// Per joint, in ArmJoints order: range, folded pose, velocity and acceleration limits.
ArmQ ArmMin(const ShellyParams& p);
ArmQ ArmMax(const ShellyParams& p);
ArmQ ArmFold(const ShellyParams& p);
/// The folded pose as a Command's arm_rad.
std::vector<double> ArmFoldVector(const ShellyParams& p);
/// Joint angles as read or commanded (JointState::arm_rad) as an ArmQ.
inline ArmQ ArmQOf(const std::vector<double>& q) {
  return Eigen::Map<const ArmQ>(q.data(), static_cast<Eigen::Index>(q.size()));
}
ArmQ ArmMaxVelocity(const ShellyParams& p);
ArmQ ArmMaxAccel(const ShellyParams& p);
/// Whether every joint of `q` is within its range.
bool ArmWithinLimits(const ShellyParams& p, const ArmQ& q);

/// Forward kinematics of the arm: the gripper frame G in B.
Eigen::Isometry3d ArmForwardKinematics(const ShellyParams& p, const ArmQ& q);
/// Geometric Jacobian (rows: linear x,y,z then angular x,y,z, in B) of the gripper frame.
using ArmJacobianMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 7>;
ArmJacobianMatrix ArmJacobian(const ShellyParams& p, const ArmQ& q);
/// The joint angles that put the gripper frame's origin (the finger tips) at `target_B` with
/// the hand pitched `pitch_rad` below the horizontal (pi/2 points it straight down), elbow up,
/// heading where the shoulder's yaw points to the target, rolls at 0 (the 7-DOF's elbow in the
/// vertical plane); none if out of reach or beyond a joint limit. The fingers close along the
/// horizontal perpendicular to the shoulder's yaw direction.
std::optional<ArmQ> ArmInverseKinematics(const ShellyParams& p, const Eigen::Vector3d& target_B,
                                         double pitch_rad);
/// The joint angles that put the gripper frame exactly at `X_BG` (within 1e-6 m and rad), or
/// none: out of reach, beyond a limit, or an orientation the arm cannot take (the 4-DOF's
/// fingers close across its yaw direction; the 5-DOF's approach lies in the vertical plane of
/// its yaw). The 7-DOF's elbow swivels `elbow_angle_rad` about the line from the shoulder to
/// the wrist: 0 puts it in the vertical plane through that line, above it; positive turns it
/// to the line's left (the redundancy angle theta of ch. 6, q = IK(x, theta)).
std::optional<ArmQ> ArmInverseKinematics(const ShellyParams& p, const Eigen::Isometry3d& X_BG,
                                         double elbow_angle_rad = 0.0);
/// The arm's link frames in B after their joints: the upper arm (x along it from the
/// shoulder), the forearm (from the elbow) and the hand (from the wrist; the gripper frame is
/// hand_m along its x, the fingers slide along its y).
std::array<Eigen::Isometry3d, 3> ArmLinkFrames(const ShellyParams& p, const ArmQ& q);

/// A collision primitive of the robot in the frame it moves with.
struct RobotShape {
  enum class Kind { kBox, kCapsule, kCylinder } kind{Kind::kBox};
  Eigen::Isometry3d X{Eigen::Isometry3d::Identity()};  // in its frame; capsules and cylinders
                                                       // along z
  Eigen::Vector3d half{0, 0, 0};  // box: half extents; capsule and cylinder: radius, -, half length
  const char* name{""};
};
/// Whether `p_F`, in the frame `s` stands in (s.X places it there), lies within `margin_m` of
/// the shape.
bool ShapeContains(const RobotShape& s, const Eigen::Vector3d& p_F, double margin_m);
/// What does not move with the arm, in B: the base's cylinder, the torso and the tilting
/// laser's housing.
std::vector<RobotShape> BodyShapes(const ShellyParams& p);
/// The first of BodyShapes (grown by margin_m) that hides `target_B` from the head camera
/// pointed at it (HeadLookAt), or "" if the line of sight is clear: close below the head, the
/// tilting laser's housing hides the floor and low tabletops straight ahead.
std::string SightBlockedBy(const ShellyParams& p, const Eigen::Vector3d& target_B, double margin_m);
/// Each arm link's shapes in its link frame (ArmLinkFrames order): the upper arm's capsule, the
/// forearm's, then the hand's box and its fingers `gripper_m` from the middle.
std::array<std::vector<RobotShape>, 3> ArmShapes(const ShellyParams& p, double gripper_m);

/// Yoshikawa manipulability sqrt(det(J_v J_v^T)) of the positional Jacobian.
double ArmManipulability(const ShellyParams& p, const ArmQ& q);

}  // namespace seekbench::robots
