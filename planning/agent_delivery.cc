// The executive's delivery: grasp what was found (grasp planning on the grid, a fresh look from
// the grasp pose, the arm's moves, a check that the fingers hold something, retries from the
// next pose), carry it to where the query was asked and hand it over.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "planning/agent.h"

namespace seekbench::planning {

void Agent::SetArm(Command* cmd) const {
  if (holding_) {
    const auto q = ArmReadyPose(robot_);
    cmd->arm_rad.assign(q.begin(), q.end());
    cmd->gripper_m = 0.0;
  } else {
    cmd->arm_rad.assign(robot_.arm_fold_rad.begin(), robot_.arm_fold_rad.end());
  }
}

void Agent::Fail(double t, const std::string& code, const std::string& detail) {
  failure_ = code + ": " + detail;
  state_ = QueryState::kFailed;
  follower_.Stop();
  Log(t, "failed", current_, failure_);
}

void Agent::DriveFailed(double t, const std::string& why) {
  switch (goal_) {
    case Goal::kView:
      if (!why.empty()) Log(t, "unreachable", current_, why);
      Drop(current_);
      phase_ = Phase::kChoose;
      return;
    case Goal::kGrasp:
    case Goal::kGraspFinal:
      if (!why.empty()) Log(t, "grasp_failed", current_, "grasp pose: " + why);
      ++grasp_index_;
      if (!NextGraspPose(estimate_, t)) return;
      return;
    case Goal::kPerson:
      Fail(t, "person_unreachable", why.empty() ? "no path" : why);
      return;
    case Goal::kExplore:
      if (!why.empty()) Log(t, "unreachable", -1, "frontier: " + why);
      frontier_blacklist_.push_back(drive_goal_.position());
      phase_ = Phase::kChoose;
      return;
  }
}

bool Agent::StartGrasp(const Pose2& pose, double t) {
  grasps_ = PlanGrasps(*found_target_, grid_, robot_, pose.position(), p_.grasp);
  grasp_index_ = 0;
  grasp_attempts_ = 0;
  if (grasps_.candidates.empty()) {
    Fail(t, "no_grasp", grasps_.reason);
    return false;
  }
  std::ostringstream detail;
  detail.precision(3);
  detail << grasps_.candidates.size() << " base poses; best " << grasps_.candidates[0].width_m
         << " m across the fingers";
  Log(t, "grasp_plan", current_, detail.str());
  return NextGraspPose(pose, t);
}

bool Agent::NextGraspPose(const Pose2& pose, double t) {
  for (; grasp_index_ < grasps_.candidates.size(); ++grasp_index_) {
    if (grasp_attempts_ >= p_.max_grasp_attempts) break;
    // Look first from behind the grasp pose, where the camera sees the tabletop.
    const Pose2& base = grasps_.candidates[grasp_index_].base;
    const Eigen::Vector2d back =
        base.position() -
        p_.grasp_look_back_m * Eigen::Vector2d(std::cos(base.yaw_rad), std::sin(base.yaw_rad));
    const Pose2 look{back.x(), back.y(), base.yaw_rad};
    const bool free = grid_.Free(grid_.ToCell(back)) && grid_.SegmentFree(back, base.position());
    if (DriveTo(free ? look : base, Goal::kGrasp, pose, t, "")) return true;
  }
  Fail(t, "grasp_failed",
       std::to_string(grasp_attempts_) + " grasps tried, " +
           std::to_string(grasps_.candidates.size() -
                          std::min(grasp_index_, grasps_.candidates.size())) +
           " base poses left");
  return false;
}

Command Agent::GraspLook(const Observation& obs, const Pose2& pose, double t) {
  // Look at the object again from here: it may have moved, and the estimate of the base pose
  // is better now than it was from the view pose.
  const Eigen::Vector3d target_B = pose.ToIsometry().inverse() * found_target_->centroid_W;
  const auto [pan, tilt] = robots::HeadLookAt(robot_, target_B);
  head_pan_ = pan;
  head_tilt_ = tilt;
  Command cmd = Hold();
  cmd.arm_rad[0] = robot_.arm_min_rad[0] + 0.1;  // the folded arm swung aside, out of the view
  const bool aside = std::abs(obs.joints.arm_rad[0] - cmd.arm_rad[0]) < 0.05;
  if (!obs.rgbd) {
    const bool settled = std::abs(obs.joints.head_pan_rad - pan) < p_.head_tolerance_rad &&
                         std::abs(obs.joints.head_tilt_rad - tilt) < p_.head_tolerance_rad;
    cmd.request_rgbd = t - phase_start_s_ >= p_.head_settle_s && settled && aside;
    return cmd;
  }
  perception::InspectParams params = p_.inspect;
  params.use_attention = false;  // this close the table does not fit the frame
  const perception::SegmentedView view = perception::SegmentView(
      *obs.rgbd, pose.ToIsometry() * obs.rgbd->X_BC, RegionOf(current_), params);
  const perception::ObjectCandidate* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& o : view.segmentation.objects) {
    const double d = (o.centroid_W - found_target_->centroid_W).head<2>().norm();
    if (d < best_d) best_d = d, best = &o;
  }
  if (best_d > p_.grasp_look_match_m) {
    std::ostringstream why;
    why.precision(3);
    why << "the object is not where it was seen (" << view.segmentation.objects.size() << " objects"
        << (view.segmentation.plane_found ? "" : ", no table plane");
    if (best) {
      why << ", the nearest " << best_d << " m away at (" << best->centroid_W.x() << ", "
          << best->centroid_W.y() << ") vs (" << found_target_->centroid_W.x() << ", "
          << found_target_->centroid_W.y() << ")";
    }
    why << ")";
    Log(t, "grasp_failed", current_, why.str());
    ++grasp_index_;
    NextGraspPose(pose, t);
    return Hold();
  }
  found_target_ = GraspTarget::Of(*best, view.segmentation.plane_height_m);
  std::ostringstream detail;
  detail.precision(3);
  detail << "object " << best_d << " m from the sighting";
  Log(t, "grasp_look", current_, detail.str());
  // The grasp pose, facing the object where it is now.
  Pose2 base = grasps_.candidates[grasp_index_].base;
  const Eigen::Vector2d to = found_target_->centroid_W.head<2>() - base.position();
  base.yaw_rad = std::atan2(to.y(), to.x());
  if (!DriveTo(base, Goal::kGraspFinal, pose, t, "")) DriveFailed(t, "");
  return Hold();
}

void Agent::StartArmGrasp(const Observation& obs, const Pose2& pose, double t) {
  const Eigen::Vector2d to = found_target_->centroid_W.head<2>() - pose.position();
  const GraspWaypoints w = GraspArmWaypoints(*found_target_, pose, robot_, p_.grasp);
  const double width = WidthAcross(*found_target_, Eigen::Vector2d(-to.y(), to.x()));
  const double opening = GripperOpening(robot_, p_.grasp);
  if (!w.ok || width > opening) {
    Log(t, "grasp_failed", current_,
        !w.ok ? "out of the arm's reach from here" : "too wide from this side");
    ++grasp_index_;
    NextGraspPose(pose, t);
    return;
  }
  ++grasp_attempts_;
  const auto ready = ArmReadyPose(robot_);
  const double open = robot_.gripper_max_m;
  arm_moves_ = {{ready, open, p_.arm_move_s},   {w.pregrasp, open, p_.arm_move_s},
                {w.grasp, open, p_.arm_move_s}, {w.grasp, 0.0, p_.gripper_close_s},
                {w.lift, 0.0, p_.arm_move_s},   {ready, 0.0, 2 * p_.arm_move_s}};
  arm_move_ = 0;
  std::copy_n(obs.joints.arm_rad.begin(), 4, arm_from_.begin());
  gripper_from_ = obs.joints.gripper_m;
  handing_over_ = false;
  phase_ = Phase::kArm;
  phase_start_s_ = t;
}

Command Agent::RunArm(const Observation& obs, const Pose2& pose, double t) {
  Command cmd;
  cmd.head_pan_rad = head_pan_;
  cmd.head_tilt_rad = head_tilt_;
  const ArmMove& m = arm_moves_[arm_move_];
  const double s = std::clamp((t - phase_start_s_) / m.duration_s, 0.0, 1.0);
  cmd.arm_rad.resize(4);
  for (int i = 0; i < 4; ++i) cmd.arm_rad[i] = arm_from_[i] + s * (m.q[i] - arm_from_[i]);
  cmd.gripper_m = gripper_from_ + s * (m.gripper_m - gripper_from_);
  if (t - phase_start_s_ < m.duration_s + p_.arm_settle_s) return cmd;
  // This move is done.
  arm_from_ = m.q;
  gripper_from_ = m.gripper_m;
  phase_start_s_ = t;
  if (++arm_move_ < arm_moves_.size()) return cmd;
  if (handing_over_) {
    // The person takes it; the hand opens on the next command.
    state_ = QueryState::kDelivered;
    holding_ = false;
    world_.RemoveEdgesFrom(EdgeKind::kHolds, robot_node_);
    world_.SetEdge(EdgeKind::kHolds, person_node_, found_node_, 1.0, t);
    Log(t, "hand_over", -1, query_);
    return cmd;
  }
  std::ostringstream detail;
  detail.precision(3);
  detail << "fingers " << obs.joints.gripper_m << " m from the middle";
  if (obs.joints.gripper_m >= p_.min_grip_opening_m) {
    holding_ = true;
    world_.RemoveEdgesFrom(EdgeKind::kOn, found_node_);
    world_.SetEdge(EdgeKind::kHolds, robot_node_, found_node_, 1.0, t);
    Log(t, "grasped", current_, detail.str());
    phase_ = Phase::kChoose;
    return cmd;
  }
  Log(t, "grasp_failed", current_, detail.str() + ": nothing held");
  if (grasp_attempts_ >= p_.max_grasp_attempts) {
    Fail(t, "grasp_failed", std::to_string(grasp_attempts_) + " grasps held nothing");
    return cmd;
  }
  // Try again from the next pose: the look there finds the object where it is now.
  ++grasp_index_;
  NextGraspPose(pose, t);
  return cmd;
}

bool Agent::GoToPerson(const Pose2& pose, double t) {
  const Node& person = world_.node(person_node_);
  const Eigen::Vector2d p = person.position_W.head<2>();
  if ((pose.position() - p).norm() < 0.5) {
    // Here: hold the object out in front and open the hand once the person has it.
    const auto out = robots::ArmInverseKinematics(robot_, Eigen::Vector3d(0.5, 0.0, 1.0), M_PI / 2);
    const auto ready = ArmReadyPose(robot_);
    arm_moves_ = {{out ? *out : ready, 0.0, p_.arm_move_s}};
    arm_move_ = 0;
    arm_from_ = ready;
    gripper_from_ = 0.0;
    handing_over_ = true;
    phase_ = Phase::kArm;
    phase_start_s_ = t;
    return true;
  }
  const Pose2 goal{p.x(), p.y(), pose.yaw_rad};
  if (DriveTo(goal, Goal::kPerson, pose, t, "")) return true;
  Fail(t, "person_unreachable", "no path back to where the query was asked");
  return false;
}

}  // namespace seekbench::planning
