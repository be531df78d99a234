#include "planning/path_follower.h"

#include <algorithm>
#include <cmath>

#include "core/geometry2d.h"

namespace seekbench::planning {

void PathFollower::SetPath(std::vector<Eigen::Vector2d> waypoints, double goal_yaw_rad) {
  path_ = std::move(waypoints);
  segment_ = 0;
  goal_yaw_ = goal_yaw_rad;
  arrived_ = path_.empty();
  turn_sign_ = 0;
}

void PathFollower::Stop() {
  path_.clear();
  arrived_ = false;
  v_world_.setZero();
  wz_ = 0;
  turn_sign_ = 0;
}

Eigen::Vector2d PathFollower::Carrot(const Eigen::Vector2d& p) {
  // Advance the segment index past segments whose end is closer than the lookahead.
  const double lookahead = cautious_ ? p_.cautious_lookahead_m : p_.lookahead_m;
  while (segment_ + 1 < path_.size() - 1 && (path_[segment_ + 1] - p).norm() < lookahead) {
    ++segment_;
  }
  const Eigen::Vector2d a = path_[segment_], b = path_[std::min(segment_ + 1, path_.size() - 1)];
  const Eigen::Vector2d ab = b - a;
  const Eigen::Vector2d foot = ab.squaredNorm() > 1e-12 ? ClosestPointOnSegment(p, a, b) : b;
  const double remain = (b - foot).norm();
  if (remain > lookahead) return foot + ab.normalized() * lookahead;
  return b;
}

Command PathFollower::Update(const Pose2& pose, double dt_s) {
  Command cmd;
  if (path_.empty() || arrived_) {
    v_world_.setZero();
    wz_ = 0;
    return cmd;
  }
  const Eigen::Vector2d p = pose.position();
  const Eigen::Vector2d goal = path_.back();
  const double to_goal = (goal - p).norm();
  const double yaw_err = WrapAngle(goal_yaw_ - pose.yaw_rad);
  if (to_goal < p_.goal_tolerance_m && std::abs(yaw_err) < p_.yaw_tolerance_rad) {
    arrived_ = true;
    v_world_.setZero();
    wz_ = 0;
    return cmd;
  }
  // Remaining path length along the polyline from the carrot's segment.
  double remaining = to_goal;
  if (path_.size() > 1) {
    remaining = (path_[std::min(segment_ + 1, path_.size() - 1)] - p).norm();
    for (std::size_t i = segment_ + 1; i + 1 < path_.size(); ++i)
      remaining += (path_[i + 1] - path_[i]).norm();
  }
  const Eigen::Vector2d carrot = Carrot(p);
  const Eigen::Vector2d dir = carrot - p;
  const double speed =
      std::min({cautious_ ? std::min(p_.max_speed_mps, p_.cautious_speed_mps) : p_.max_speed_mps,
                std::sqrt(2.0 * 0.8 * p_.max_accel_mps2 * remaining), 2.0 * to_goal + 0.02});
  Eigen::Vector2d v_des =
      dir.norm() > 1e-6 ? Eigen::Vector2d(dir.normalized() * speed) : Eigen::Vector2d::Zero();
  if (to_goal < p_.goal_tolerance_m) v_des.setZero();
  const Eigen::Vector2d dv = v_des - v_world_;
  const double max_dv = p_.max_accel_mps2 * dt_s;
  v_world_ += dv.norm() > max_dv ? Eigen::Vector2d(dv.normalized() * max_dv) : dv;
  const bool facing_travel = face_travel_m_ > 0 && remaining > face_travel_m_ && dir.norm() > 1e-6;
  const double heading_err =
      facing_travel ? WrapAngle(std::atan2(dir.y(), dir.x()) - pose.yaw_rad) : yaw_err;
  double wz_des =
      std::clamp(p_.yaw_gain * heading_err, -p_.max_yaw_rate_radps, p_.max_yaw_rate_radps);
  if (!facing_travel || std::abs(heading_err) < p_.yaw_tolerance_rad) turn_sign_ = 0;
  if (facing_travel && turn_clear_) {
    // Where a turn at `wz` would bring the base's heading: turn_lookahead_s on, then braked.
    auto clear = [&](double wz) {
      const double reach =
          wz * p_.turn_lookahead_s + wz * std::abs(wz) / (2 * p_.max_yaw_accel_radps2);
      return turn_clear_(Pose2{p.x(), p.y(), pose.yaw_rad + reach});
    };
    // Blocked one way, a turn of more than a right angle goes the other way round, and keeps to
    // it until it faces the travel; a smaller one waits while the base drives on.
    if (turn_sign_ != 0) wz_des = turn_sign_ * std::abs(wz_des);
    if (std::abs(wz_des) > 1e-6 && turn_clear_(pose) && !clear(wz_des)) {
      if (turn_sign_ == 0 && std::abs(heading_err) > M_PI / 2 && clear(-wz_des)) {
        turn_sign_ = wz_des > 0 ? -1 : 1;
        wz_des = -wz_des;
      } else {
        wz_des = 0.0;
      }
    }
  }
  const double max_dw = p_.max_yaw_accel_radps2 * dt_s;
  wz_ += std::clamp(wz_des - wz_, -max_dw, max_dw);
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  cmd.vx_mps = c * v_world_.x() + s * v_world_.y();
  cmd.vy_mps = -s * v_world_.x() + c * v_world_.y();
  cmd.wz_radps = wz_;
  return cmd;
}

}  // namespace seekbench::planning
