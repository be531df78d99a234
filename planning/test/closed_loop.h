#pragma once
// A kinematic closed loop for the agent's tests, without a simulator: a base that moves exactly
// as commanded (odometry is the true pose) and a base laser cast against line segments at 5 Hz.
// The head, arm and gripper reach what was commanded at once. No camera: a frame asked for never
// comes.

#include <cmath>
#include <vector>

#include "planning/scan_matcher.h"
#include "planning/test/test_map.h"
#include "robots/shelly.h"

namespace seekbench::planning::testing {

class KinematicLoop {
 public:
  /// `segments`: what the laser sees (the map's walls and anything the map does not show).
  KinematicLoop(std::vector<Segment2> segments, const Pose2& start,
                const robots::ShellyParams& robot = {})
      : segments_(std::move(segments)), pose_(start), X_BL_(robots::BaseLaserInBase(robot)) {}

  /// The observation at the current time.
  Observation Observe() const {
    Observation obs;
    obs.stamp_s = t_;
    obs.odometry = pose_;
    obs.joints = joints_;
    if (std::fmod(t_ + 1e-9, 0.2) < dt_) {
      const Eigen::Isometry3d X_WL = pose_.ToIsometry() * X_BL_;
      const Pose2 laser{X_WL.translation().x(), X_WL.translation().y(), pose_.yaw_rad};
      obs.base_scan = CastScan(segments_, laser, 1080, 1.5 * M_PI, 30.0);
      obs.base_scan.stamp_s = t_;
    }
    return obs;
  }
  /// Moves the base by `cmd` for one tick and advances the clock.
  void Apply(const Command& cmd) {
    const double c = std::cos(pose_.yaw_rad), s = std::sin(pose_.yaw_rad);
    pose_.x_m += dt_ * (c * cmd.vx_mps - s * cmd.vy_mps);
    pose_.y_m += dt_ * (s * cmd.vx_mps + c * cmd.vy_mps);
    pose_.yaw_rad = WrapAngle(pose_.yaw_rad + dt_ * cmd.wz_radps);
    joints_.head_pan_rad = cmd.head_pan_rad;
    joints_.head_tilt_rad = cmd.head_tilt_rad;
    if (cmd.arm_rad.size() == 4) joints_.arm_rad = cmd.arm_rad;
    joints_.gripper_m = cmd.gripper_m;
    t_ += dt_;
  }
  const Pose2& pose() const { return pose_; }
  double time() const { return t_; }
  double dt() const { return dt_; }
  const std::vector<Segment2>& segments() const { return segments_; }

 private:
  std::vector<Segment2> segments_;
  Pose2 pose_;
  Eigen::Isometry3d X_BL_;
  JointState joints_{0.0, 0.35, 0.0, {0.0, 0.0, 0.0, 0.0}, 0.04};
  double t_{0};
  double dt_{0.05};
};

}  // namespace seekbench::planning::testing
