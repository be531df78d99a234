#include <algorithm>
#include <cmath>

#include "core/types.h"
#include "robots/shelly.h"

namespace seekbench::robots {
namespace {

Eigen::Isometry3d Trans(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}
Eigen::Isometry3d Rot(const Eigen::Vector3d& axis, double a) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(a, axis).toRotationMatrix();
  return X;
}

// Optical frame in the head's tilt body: x_C = -y, y_C = -z, z_C = +x.
Eigen::Matrix3d OpticalInTilt() {
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, -1, 0);
  R.col(1) = Eigen::Vector3d(0, 0, -1);
  R.col(2) = Eigen::Vector3d(1, 0, 0);
  return R;
}

}  // namespace

Eigen::Isometry3d HeadCameraInBase(const ShellyParams& p, double pan_rad, double tilt_rad) {
  Eigen::Isometry3d X_TC = Trans(p.camera_forward_m, 0, p.camera_up_m);
  X_TC.linear() = OpticalInTilt();
  return Trans(0, 0, p.head_pan_height_m) * Rot(Eigen::Vector3d::UnitZ(), pan_rad) *
         Rot(Eigen::Vector3d::UnitY(), tilt_rad) * X_TC;
}

std::array<double, 2> HeadLookAt(const ShellyParams& p, const Eigen::Vector3d& target_B) {
  const Eigen::Vector3d d = target_B - Eigen::Vector3d(0, 0, p.head_pan_height_m);
  const double pan =
      std::clamp(std::atan2(d.y(), d.x()), -p.head_pan_limit_rad, p.head_pan_limit_rad);
  const double horizontal = std::hypot(d.x(), d.y());
  // The camera sits camera_up_m above the tilt axis; ignore that small offset in the aim,
  // then refine once so the optical axis passes through the target.
  double tilt = std::atan2(-d.z(), horizontal);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Isometry3d X_BC = HeadCameraInBase(p, pan, tilt);
    const Eigen::Vector3d t_C = X_BC.inverse() * target_B;
    tilt += std::atan2(t_C.y(), t_C.z());
  }
  return {pan, std::clamp(tilt, p.head_tilt_min_rad, p.head_tilt_max_rad)};
}

Eigen::Isometry3d BaseLaserInBase(const ShellyParams& p) {
  return Trans(p.base_laser_forward_m, 0, p.base_laser_height_m);
}

Eigen::Isometry3d TiltLaserInBase(const ShellyParams& p, double tilt_rad) {
  return Trans(p.tilt_laser_forward_m, 0, p.tilt_laser_height_m) *
         Rot(Eigen::Vector3d::UnitY(), tilt_rad);
}

namespace {
// Frames after each joint, for FK and the Jacobian: index i is the frame of joint i.
std::array<Eigen::Isometry3d, 5> ArmFrames(const ShellyParams& p, const std::array<double, 4>& q) {
  std::array<Eigen::Isometry3d, 5> f;
  Eigen::Isometry3d X = Trans(p.arm_mount_B.x(), p.arm_mount_B.y(), p.arm_mount_B.z());
  f[0] = X;
  X = X * Rot(Eigen::Vector3d::UnitZ(), q[0]);
  f[1] = X;
  X = X * Rot(Eigen::Vector3d::UnitY(), q[1]) * Trans(p.upper_arm_m, 0, 0);
  f[2] = X;
  X = X * Rot(Eigen::Vector3d::UnitY(), q[2]) * Trans(p.forearm_m, 0, 0);
  f[3] = X;
  X = X * Rot(Eigen::Vector3d::UnitY(), q[3]) * Trans(p.hand_m, 0, 0);
  f[4] = X;
  return f;
}
}  // namespace

Eigen::Isometry3d ArmForwardKinematics(const ShellyParams& p, const std::array<double, 4>& q) {
  return ArmFrames(p, q)[4];
}

Eigen::Matrix<double, 6, 4> ArmJacobian(const ShellyParams& p, const std::array<double, 4>& q) {
  const auto f = ArmFrames(p, q);
  const Eigen::Vector3d tip = f[4].translation();
  // Joint axes in B and points on them: joint 0 about z at f[0]; joints 1..3 about the local y
  // at the start of their link (f[1], f[2], f[3]).
  const std::array<Eigen::Vector3d, 4> axis = {
      f[0].linear() * Eigen::Vector3d::UnitZ(), f[1].linear() * Eigen::Vector3d::UnitY(),
      f[2].linear() * Eigen::Vector3d::UnitY(), f[3].linear() * Eigen::Vector3d::UnitY()};
  const std::array<Eigen::Vector3d, 4> point = {f[0].translation(), f[1].translation(),
                                                f[2].translation(), f[3].translation()};
  Eigen::Matrix<double, 6, 4> J;
  for (int i = 0; i < 4; ++i) {
    J.block<3, 1>(0, i) = axis[i].cross(tip - point[i]);
    J.block<3, 1>(3, i) = axis[i];
  }
  return J;
}

std::optional<std::array<double, 4>> ArmInverseKinematics(const ShellyParams& p,
                                                          const Eigen::Vector3d& target_B,
                                                          double pitch_rad) {
  // In the arm's vertical plane: a along the shoulder's yaw direction, b downward, so each
  // link at cumulative pitch phi points along (cos phi, sin phi).
  const Eigen::Vector3d d = target_B - p.arm_mount_B;
  const double yaw = std::atan2(d.y(), d.x());
  const double a = std::hypot(d.x(), d.y()) - p.hand_m * std::cos(pitch_rad);
  const double b = -d.z() - p.hand_m * std::sin(pitch_rad);
  const double l1 = p.upper_arm_m, l2 = p.forearm_m;
  const double c2 = (a * a + b * b - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (c2 < -1.0 || c2 > 1.0) return std::nullopt;
  const double q2 = std::acos(c2);  // >= 0: the elbow bends down, so it stays up
  const double q1 = std::atan2(b, a) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
  const std::array<double, 4> q{{yaw, q1, q2, WrapAngle(pitch_rad - q1 - q2)}};
  for (int i = 0; i < 4; ++i) {
    if (q[i] < p.arm_min_rad[i] || q[i] > p.arm_max_rad[i]) return std::nullopt;
  }
  return q;
}

double ArmManipulability(const ShellyParams& p, const std::array<double, 4>& q) {
  const Eigen::Matrix<double, 3, 4> Jv = ArmJacobian(p, q).topRows<3>();
  return std::sqrt(std::max(0.0, (Jv * Jv.transpose()).determinant()));
}

}  // namespace seekbench::robots

namespace seekbench::robots {
namespace {

// A capsule or cylinder along x from 0 to `length_m` in its link frame (the MJCF's fromto).
RobotShape AlongX(RobotShape::Kind kind, double radius_m, double length_m, const char* name) {
  RobotShape s;
  s.kind = kind;
  s.X = Trans(0.5 * length_m, 0, 0) * Rot(Eigen::Vector3d::UnitY(), M_PI / 2);
  s.half = Eigen::Vector3d(radius_m, radius_m, 0.5 * length_m);
  s.name = name;
  return s;
}

RobotShape Box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, const char* name) {
  RobotShape s;
  s.X = Trans(centre.x(), centre.y(), centre.z());
  s.half = half;
  s.name = name;
  return s;
}

}  // namespace

std::array<Eigen::Isometry3d, 3> ArmLinkFrames(const ShellyParams& p,
                                               const std::array<double, 4>& q) {
  const auto f = ArmFrames(p, q);
  return {f[1] * Rot(Eigen::Vector3d::UnitY(), q[1]), f[2] * Rot(Eigen::Vector3d::UnitY(), q[2]),
          f[3] * Rot(Eigen::Vector3d::UnitY(), q[3])};
}

std::vector<RobotShape> BodyShapes(const ShellyParams& p) {
  RobotShape base;
  base.kind = RobotShape::Kind::kCylinder;
  base.X = Trans(0, 0, p.base_clearance_m + 0.5 * p.base_height_m);
  base.half = Eigen::Vector3d(p.base_radius_m, p.base_radius_m, 0.5 * p.base_height_m);
  base.name = "base";
  const double torso_half_z = 0.5 * (p.torso_top_m - p.base_height_m);
  return {
      base,
      Box({p.torso_forward_m, 0, 0.5 * (p.torso_top_m + p.base_height_m)},
          {p.torso_half_m.x(), p.torso_half_m.y(), torso_half_z}, "torso"),
      Box({p.tilt_laser_forward_m, 0, p.tilt_laser_height_m}, {0.03, 0.03, 0.03}, "tilt_laser")};
}

std::array<std::vector<RobotShape>, 3> ArmShapes(const ShellyParams& p, double gripper_m) {
  const double finger_x = p.hand_m - p.finger_half_m.x();
  return {std::vector<RobotShape>{
              AlongX(RobotShape::Kind::kCapsule, p.upper_arm_radius_m, p.upper_arm_m, "upper_arm")},
          std::vector<RobotShape>{
              AlongX(RobotShape::Kind::kCapsule, p.forearm_radius_m, p.forearm_m, "forearm")},
          std::vector<RobotShape>{Box({p.hand_half_m.x(), 0, 0}, p.hand_half_m, "hand"),
                                  Box({finger_x, gripper_m, 0}, p.finger_half_m, "finger_left"),
                                  Box({finger_x, -gripper_m, 0}, p.finger_half_m, "finger_right")}};
}

}  // namespace seekbench::robots
