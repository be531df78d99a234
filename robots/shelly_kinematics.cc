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

const char* ArmKindName(ArmKind kind) {
  switch (kind) {
    case ArmKind::k4Dof:
      return "4dof";
    case ArmKind::k5Dof:
      return "5dof";
    case ArmKind::k7Dof:
      return "7dof";
  }
  return "?";
}

const std::vector<ArmJoint>& ArmJoints(ArmKind kind) {
  static const std::vector<ArmJoint> four = {{"shoulder_yaw", 'z', 0, 0},
                                             {"shoulder_pitch", 'y', 0, 1},
                                             {"elbow", 'y', 1, 2},
                                             {"wrist", 'y', 2, 3}};
  static const std::vector<ArmJoint> five = {{"shoulder_yaw", 'z', 0, 0},
                                             {"shoulder_pitch", 'y', 0, 1},
                                             {"elbow", 'y', 1, 2},
                                             {"wrist", 'y', 2, 3},
                                             {"wrist_roll", 'x', 2, -1}};
  static const std::vector<ArmJoint> seven = {
      {"shoulder_yaw", 'z', 0, 0}, {"shoulder_pitch", 'y', 0, 1}, {"upper_arm_roll", 'x', 0, -1},
      {"elbow", 'y', 1, 2},        {"forearm_roll", 'x', 1, -1},  {"wrist", 'y', 2, 3},
      {"wrist_roll", 'x', 2, -1}};
  switch (kind) {
    case ArmKind::k5Dof:
      return five;
    case ArmKind::k7Dof:
      return seven;
    case ArmKind::k4Dof:
      break;
  }
  return four;
}

namespace {

// Per joint: the main joints' entry of `main`, else `roll`.
ArmQ PerJoint(const ShellyParams& p, const std::array<double, 4>& main, double roll) {
  const auto& joints = ArmJoints(p.arm);
  ArmQ q(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t i = 0; i < joints.size(); ++i) {
    q[i] = joints[i].main >= 0 ? main[joints[i].main] : roll;
  }
  return q;
}

Eigen::Vector3d Axis(char axis) {
  return axis == 'z'   ? Eigen::Vector3d::UnitZ()
         : axis == 'y' ? Eigen::Vector3d::UnitY()
                       : Eigen::Vector3d::UnitX();
}

// The chain's frames: each joint's frame before its rotation (where its axis lies) and after
// it, and the gripper frame.
struct ArmChainFrames {
  std::array<Eigen::Isometry3d, 7> at, after;
  Eigen::Isometry3d gripper;
  int n{0};
};

ArmChainFrames ArmFrames(const ShellyParams& p, const ArmQ& q) {
  const auto& joints = ArmJoints(p.arm);
  ArmChainFrames f;
  f.n = static_cast<int>(joints.size());
  Eigen::Isometry3d X = Trans(p.arm_mount_B.x(), p.arm_mount_B.y(), p.arm_mount_B.z());
  int segment = 0;
  for (int i = 0; i < f.n; ++i) {
    for (; segment < joints[i].segment; ++segment) {
      X = X * Trans(segment == 0 ? p.upper_arm_m : p.forearm_m, 0, 0);
    }
    f.at[i] = X;
    X = X * Rot(Axis(joints[i].axis), q[i]);
    f.after[i] = X;
  }
  f.gripper = X * Trans(p.hand_m, 0, 0);
  return f;
}

Eigen::Matrix3d RotX(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).matrix(); }
Eigen::Matrix3d RotY(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix(); }
Eigen::Matrix3d RotZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }

// The yaw, shoulder pitch, elbow and wrist pitch that put the wrist (the hand's joint) at
// `wrist_B` with the hand pitched `pitch_rad`, heading `yaw`; elbow up. Not limit-checked.
std::optional<std::array<double, 4>> PlanarIk(const ShellyParams& p, const Eigen::Vector3d& wrist_B,
                                              double yaw, double pitch_rad) {
  const Eigen::Vector3d d = wrist_B - p.arm_mount_B;
  const double a = d.x() * std::cos(yaw) + d.y() * std::sin(yaw);
  const double b = -d.z();
  const double l1 = p.upper_arm_m, l2 = p.forearm_m;
  const double c2 = (a * a + b * b - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (c2 < -1.0 || c2 > 1.0) return std::nullopt;
  const double q2 = std::acos(c2);
  const double q1 = std::atan2(b, a) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
  return std::array<double, 4>{{yaw, q1, q2, WrapAngle(pitch_rad - q1 - q2)}};
}

// Rx(a) Ry(b) Rx(c) = R (the 7-DOF's spherical wrist: forearm roll, wrist pitch, wrist roll),
// the solution of the smaller rolls that `ok` accepts.
template <class Ok>
std::optional<std::array<double, 3>> RollPitchRoll(const Eigen::Matrix3d& R, Ok ok) {
  const double cb = std::clamp(R(0, 0), -1.0, 1.0);
  const double sb = std::sqrt(std::max(0.0, 1.0 - cb * cb));
  if (sb < 1e-9) {
    if (cb < 0) return std::nullopt;  // the hand folded back on the forearm
    const std::array<double, 3> w{{0.0, 0.0, std::atan2(R(2, 1), R(1, 1))}};
    return ok(w) ? std::optional(w) : std::nullopt;
  }
  std::optional<std::array<double, 3>> best;
  for (double sign : {1.0, -1.0}) {
    const std::array<double, 3> w{{std::atan2(sign * R(1, 0), -sign * R(2, 0)),
                                   std::atan2(sign * sb, cb),
                                   std::atan2(sign * R(0, 1), sign * R(0, 2))}};
    if (!ok(w)) continue;
    if (!best || std::abs(w[0]) + std::abs(w[2]) < std::abs((*best)[0]) + std::abs((*best)[2])) {
      best = w;
    }
  }
  return best;
}

// Whether `q` puts the gripper at `X_BG`.
bool Reaches(const ShellyParams& p, const ArmQ& q, const Eigen::Isometry3d& X_BG) {
  const Eigen::Isometry3d X = ArmForwardKinematics(p, q);
  return (X.translation() - X_BG.translation()).norm() < 1e-6 &&
         (X.linear() - X_BG.linear()).cwiseAbs().maxCoeff() < 1e-6;
}

// The 4- and 5-DOF arms: the yaw from the wrist, the approach in its vertical plane.
std::optional<ArmQ> PlanarArmIk(const ShellyParams& p, const Eigen::Isometry3d& X_BG) {
  const Eigen::Matrix3d& R = X_BG.linear();
  const Eigen::Vector3d wrist = X_BG.translation() - p.hand_m * R.col(0);
  const Eigen::Vector3d d = wrist - p.arm_mount_B;
  if (std::hypot(d.x(), d.y()) < 1e-6) return std::nullopt;
  const double yaw = std::atan2(d.y(), d.x());
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0);
  const Eigen::Vector3d across(-std::sin(yaw), std::cos(yaw), 0);
  if (std::abs(R.col(0).dot(across)) > 1e-6) return std::nullopt;
  const double pitch = std::atan2(-R.col(0).z(), R.col(0).dot(heading));
  const auto main = PlanarIk(p, wrist, yaw, pitch);
  if (!main) return std::nullopt;
  ArmQ q = PerJoint(p, *main, 0.0);
  if (p.arm == ArmKind::k5Dof) {
    const Eigen::Matrix3d before = RotZ(yaw) * RotY(pitch);
    q[4] = std::atan2(before.col(2).dot(R.col(1)), before.col(1).dot(R.col(1)));
  }
  if (!ArmWithinLimits(p, q) || !Reaches(p, q, X_BG)) return std::nullopt;
  return q;
}

// The 7-DOF arm (shoulder yaw, pitch, roll; elbow; forearm roll, wrist pitch, roll).
std::optional<ArmQ> SpatialArmIk(const ShellyParams& p, const Eigen::Isometry3d& X_BG,
                                 double elbow_angle_rad) {
  const double l1 = p.upper_arm_m, l2 = p.forearm_m;
  const Eigen::Vector3d S = p.arm_mount_B;
  const Eigen::Vector3d W = X_BG.translation() - p.hand_m * X_BG.linear().col(0);
  const Eigen::Vector3d v = W - S;
  const double d = v.norm();
  const double c_elbow = (d * d - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (d < 1e-6 || c_elbow <= -1.0 || c_elbow >= 1.0 - 1e-9) return std::nullopt;
  const Eigen::Vector3d u = v / d;
  // The elbow on its circle about the shoulder-wrist line: angle 0 straight up from the line
  // (across it if the line is vertical), positive to the line's left.
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - u.z() * u;
  if (up.norm() < 1e-6) up = Eigen::Vector3d::UnitX() - u.x() * u;
  up.normalize();
  const Eigen::Vector3d left = up.cross(u);
  const double c_shoulder = (l1 * l1 + d * d - l2 * l2) / (2 * l1 * d);
  const double s_shoulder = std::sqrt(std::max(0.0, 1.0 - c_shoulder * c_shoulder));
  const Eigen::Vector3d a1 = c_shoulder * u + s_shoulder * (std::cos(elbow_angle_rad) * up +
                                                            std::sin(elbow_angle_rad) * left);
  const Eigen::Vector3d a2 = (W - (S + l1 * a1)) / l2;
  const double elbow = std::acos(std::clamp(c_elbow, -1.0, 1.0));
  // The upper arm's roll turns its y (the elbow's axis) normal to the arm's plane.
  const Eigen::Vector3d z_upper = (std::cos(elbow) * a1 - a2) / std::sin(elbow);
  const Eigen::Vector3d y_upper = z_upper.cross(a1);
  const ArmQ lo = ArmMin(p), hi = ArmMax(p);
  auto within = [&](int i, double a) { return a >= lo[i] && a <= hi[i]; };
  // The upper arm's direction as a yaw and a pitch, two ways: pitched within a quarter turn
  // of the horizontal, or over the top (yaw half a turn round, as the 4-DOF arm reaches up and
  // back); the one within the limits with the smaller rolls.
  const double yaw0 = std::atan2(a1.y(), a1.x());
  const double pitch0 = std::atan2(-a1.z(), std::hypot(a1.x(), a1.y()));
  std::optional<ArmQ> best;
  double best_rolls = 0;
  for (const auto& [yaw, pitch] :
       {std::pair{yaw0, pitch0}, std::pair{WrapAngle(yaw0 + M_PI), WrapAngle(M_PI - pitch0)}}) {
    if (!within(0, yaw) || !within(1, pitch)) continue;
    const Eigen::Matrix3d R1 = RotZ(yaw) * RotY(pitch);
    const Eigen::Vector3d y_local = R1.transpose() * y_upper;
    const double roll = std::atan2(y_local.z(), y_local.y());
    const Eigen::Matrix3d R_forearm = R1 * RotX(roll) * RotY(elbow);
    const auto wrist = RollPitchRoll(R_forearm.transpose() * X_BG.linear(), [&](const auto& w) {
      return within(4, w[0]) && within(5, w[1]) && within(6, w[2]);
    });
    if (!wrist) continue;
    const ArmQ q = MakeArmQ({yaw, pitch, roll, elbow, (*wrist)[0], (*wrist)[1], (*wrist)[2]});
    if (!ArmWithinLimits(p, q) || !Reaches(p, q, X_BG)) continue;
    const double rolls = std::abs(q[2]) + std::abs(q[4]) + std::abs(q[6]);
    if (!best || rolls < best_rolls) best = q, best_rolls = rolls;
  }
  return best;
}

}  // namespace

ArmQ ArmMin(const ShellyParams& p) { return PerJoint(p, p.arm_min_rad, -p.arm_roll_limit_rad); }
ArmQ ArmMax(const ShellyParams& p) { return PerJoint(p, p.arm_max_rad, p.arm_roll_limit_rad); }
ArmQ ArmFold(const ShellyParams& p) { return PerJoint(p, p.arm_fold_rad, 0.0); }
std::vector<double> ArmFoldVector(const ShellyParams& p) {
  const ArmQ q = ArmFold(p);
  return std::vector<double>(q.data(), q.data() + q.size());
}
ArmQ ArmMaxVelocity(const ShellyParams& p) {
  return PerJoint(p, p.arm_max_velocity_radps, p.arm_roll_max_velocity_radps);
}
ArmQ ArmMaxAccel(const ShellyParams& p) {
  return PerJoint(p, p.arm_max_accel_radps2, p.arm_roll_max_accel_radps2);
}

bool ArmWithinLimits(const ShellyParams& p, const ArmQ& q) {
  if (q.size() != ArmDof(p)) return false;
  return (q.array() >= ArmMin(p).array()).all() && (q.array() <= ArmMax(p).array()).all();
}

Eigen::Isometry3d ArmForwardKinematics(const ShellyParams& p, const ArmQ& q) {
  return ArmFrames(p, q).gripper;
}

ArmJacobianMatrix ArmJacobian(const ShellyParams& p, const ArmQ& q) {
  const auto& joints = ArmJoints(p.arm);
  const ArmChainFrames f = ArmFrames(p, q);
  const Eigen::Vector3d tip = f.gripper.translation();
  // Each joint's axis in B and a point on it: where the joint sits, before its rotation.
  ArmJacobianMatrix J(6, f.n);
  for (int i = 0; i < f.n; ++i) {
    const Eigen::Vector3d axis = f.at[i].linear() * Axis(joints[i].axis);
    J.block<3, 1>(0, i) = axis.cross(tip - f.at[i].translation());
    J.block<3, 1>(3, i) = axis;
  }
  return J;
}

std::optional<ArmQ> ArmInverseKinematics(const ShellyParams& p, const Eigen::Vector3d& target_B,
                                         double pitch_rad) {
  if (p.arm != ArmKind::k4Dof) {
    const Eigen::Vector3d d = target_B - p.arm_mount_B;
    Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();
    X_BG.linear() = RotZ(std::atan2(d.y(), d.x())) * RotY(pitch_rad);
    X_BG.translation() = target_B;
    return ArmInverseKinematics(p, X_BG, 0.0);
  }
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
  const ArmQ q = MakeArmQ({yaw, q1, q2, WrapAngle(pitch_rad - q1 - q2)});
  if (!ArmWithinLimits(p, q)) return std::nullopt;
  return q;
}

std::optional<ArmQ> ArmInverseKinematics(const ShellyParams& p, const Eigen::Isometry3d& X_BG,
                                         double elbow_angle_rad) {
  return p.arm == ArmKind::k7Dof ? SpatialArmIk(p, X_BG, elbow_angle_rad) : PlanarArmIk(p, X_BG);
}

double ArmManipulability(const ShellyParams& p, const ArmQ& q) {
  const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, 7> Jv =
      ArmJacobian(p, q).topRows<3>();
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

std::array<Eigen::Isometry3d, 3> ArmLinkFrames(const ShellyParams& p, const ArmQ& q) {
  // Each link's frame after the last joint at its start.
  const auto& joints = ArmJoints(p.arm);
  const ArmChainFrames f = ArmFrames(p, q);
  std::array<Eigen::Isometry3d, 3> links;
  for (int i = 0; i < f.n; ++i) links[joints[i].segment] = f.after[i];
  return links;
}

bool ShapeContains(const RobotShape& s, const Eigen::Vector3d& p_F, double margin_m) {
  const Eigen::Vector3d p = s.X.inverse() * p_F;
  switch (s.kind) {
    case RobotShape::Kind::kBox:
      return ((p.cwiseAbs() - s.half).array() <= margin_m).all();
    case RobotShape::Kind::kCapsule: {
      const double z = std::clamp(p.z(), -s.half.z(), s.half.z());
      return (p - Eigen::Vector3d(0, 0, z)).norm() <= s.half.x() + margin_m;
    }
    case RobotShape::Kind::kCylinder:
      return std::abs(p.z()) <= s.half.z() + margin_m && p.head<2>().norm() <= s.half.x() + margin_m;
  }
  return false;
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

std::string SightBlockedBy(const ShellyParams& p, const Eigen::Vector3d& target_B,
                           double margin_m) {
  const auto [pan, tilt] = HeadLookAt(p, target_B);
  const Eigen::Vector3d camera_B = HeadCameraInBase(p, pan, tilt).translation();
  const int n = std::max(2, static_cast<int>(std::ceil((target_B - camera_B).norm() / 0.01)));
  for (const RobotShape& shape : BodyShapes(p)) {
    const Eigen::Isometry3d X_SB = shape.X.inverse();
    for (int i = 1; i < n; ++i) {
      const Eigen::Vector3d q = X_SB * (camera_B + (target_B - camera_B) * i / n);
      const bool inside = shape.kind == RobotShape::Kind::kBox
                              ? (q.cwiseAbs() - shape.half).maxCoeff() < margin_m
                              : q.head<2>().norm() < shape.half.x() + margin_m &&
                                    std::abs(q.z()) < shape.half.z() + margin_m;
      if (inside) return shape.name;
    }
  }
  return "";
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
