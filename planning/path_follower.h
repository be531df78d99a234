#pragma once
/// Local control of the holonomic base along a planned path: a carrot on the path ahead,
/// speed limited by distance to the goal and by acceleration limits, heading servoed to the
/// goal heading while driving (the omnidirectional base needs no turning in place).

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/types.h"

namespace seekbench::planning {

struct FollowerParams {
  double max_speed_mps{0.6};
  double max_accel_mps2{0.8};
  double max_yaw_rate_radps{1.2};
  double max_yaw_accel_radps2{2.0};
  double lookahead_m{0.4};
  double yaw_gain{2.0};
  double turn_lookahead_s{0.3};  // how far ahead a turn guard looks (SetTurnGuard)
  double goal_tolerance_m{0.04};
  double yaw_tolerance_rad{0.04};
  /// Near obstacles (SetCautious): a shorter lookahead cuts corners less, at a lower speed.
  double cautious_lookahead_m{0.15};
  double cautious_speed_mps{0.25};
  /// Every tunable with its range (core/params.h); the four speed and acceleration limits
  /// come from the robot model (robots/shelly.h).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("lookahead_m", &lookahead_m, 0.001, 4.0);
    a->Visit("yaw_gain", &yaw_gain, 0.0, 20.0);
    a->Visit("turn_lookahead_s", &turn_lookahead_s, 0.0, 5.0);
    a->Visit("goal_tolerance_m", &goal_tolerance_m, 0.001, 1.0);
    a->Visit("yaw_tolerance_rad", &yaw_tolerance_rad, 0.001, 3.2);
    a->Visit("cautious_lookahead_m", &cautious_lookahead_m, 0.001, 1.5);
    a->Visit("cautious_speed_mps", &cautious_speed_mps, 0.0, 2.5);
  }
};

class PathFollower {
 public:
  explicit PathFollower(FollowerParams params) : p_(params) {}
  /// Starts following `waypoints` (W) and ends facing `goal_yaw_rad`.
  void SetPath(std::vector<Eigen::Vector2d> waypoints, double goal_yaw_rad);
  /// The base twist (base frame) for the estimated pose `pose`; dt_s since the last call.
  Command Update(const Pose2& pose, double dt_s);
  bool arrived() const { return arrived_; }
  bool active() const { return !path_.empty() && !arrived_; }
  /// The path being followed and the index of the segment the carrot is on.
  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  std::size_t segment() const { return segment_; }
  void Stop();
  /// Cautious driving where obstacles are near (a narrow door): see FollowerParams.
  void SetCautious(bool cautious) { cautious_ = cautious; }
  /// Facing where the base drives, not the goal's heading, while more than `until_m` of the
  /// path is left (0: never). Carrying, the hand and what it holds stand out in front of the
  /// base: leading, they pass a door in its middle; sideways, they meet its frame.
  void SetFaceTravel(double until_m) { face_travel_m_ = until_m; }
  /// While facing travel, the base turns only toward headings where `clear` holds of the pose
  /// it would have turn_lookahead_s later (what the hand holds sweeps a wider circle than the
  /// base; next to a wall it drives on unturned until the turn is clear). Empty: no guard.
  void SetTurnGuard(std::function<bool(const Pose2&)> clear) { turn_clear_ = std::move(clear); }

 private:
  Eigen::Vector2d Carrot(const Eigen::Vector2d& p);
  FollowerParams p_;
  std::vector<Eigen::Vector2d> path_;
  std::size_t segment_{0};
  double goal_yaw_{0};
  bool arrived_{false};
  bool cautious_{false};
  double face_travel_m_{0};
  std::function<bool(const Pose2&)> turn_clear_;
  int turn_sign_{0};  // a guarded turn going the other way round (+1 left, -1 right), or 0
  Eigen::Vector2d v_world_{0, 0};
  double wz_{0};
};

}  // namespace seekbench::planning
