// Grasp and HandOver: the arm's part of the delivery.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

#include "perception/inspect.h"
#include "planning/behaviours.h"

namespace seekbench::planning {
namespace {

// The object's box in the gripper frame once the fingers close at joint angles `grasp` with
// the base at `pose`.
HeldBox HeldBoxOf(const robots::ShellyParams& robot, const Pose2& pose, const robots::ArmQ& grasp,
                  const GraspTarget& target) {
  const Eigen::Isometry3d X_WG = pose.ToIsometry() * robots::ArmForwardKinematics(robot, grasp);
  const Eigen::Isometry3d X_WO = Eigen::Translation3d(target.centroid_W.x(), target.centroid_W.y(),
                                                      target.top_z_m - 0.5 * target.height_m) *
                                 Eigen::AngleAxisd(target.yaw_rad, Eigen::Vector3d::UnitZ());
  return HeldBox{
      X_WG.inverse() * X_WO,
      0.5 * Eigen::Vector3d(target.footprint_m.x(), target.footprint_m.y(), target.height_m)};
}

// The base's twist from `at` toward `to`: proportional at `gain_per_s`, within these limits.
void ServoBase(const Pose2& at, const Pose2& to, double gain_per_s, double max_speed_mps,
               double max_yaw_rate_radps, Command* cmd) {
  const Eigen::Vector2d error_W = to.position() - at.position();
  const double c = std::cos(at.yaw_rad), s = std::sin(at.yaw_rad);
  Eigen::Vector2d v_B(c * error_W.x() + s * error_W.y(), -s * error_W.x() + c * error_W.y());
  v_B *= gain_per_s;
  if (v_B.norm() > max_speed_mps) v_B *= max_speed_mps / v_B.norm();
  cmd->vx_mps = v_B.x();
  cmd->vy_mps = v_B.y();
  cmd->wz_radps = std::clamp(gain_per_s * WrapAngle(to.yaw_rad - at.yaw_rad), -max_yaw_rate_radps,
                             max_yaw_rate_radps);
}

// Moves along `path` after its first waypoint in `total_s`, each segment its share by joint
// distance, settling only at the end.
std::vector<ArmMotion::Move> AlongPath(const std::vector<robots::ArmQ>& path, double gripper_m,
                                       double total_s) {
  std::vector<double> length(path.size(), 0.0);
  double sum = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    for (Eigen::Index i = 0; i < path[k].size(); ++i)
      length[k] = std::max(length[k], std::abs(path[k][i] - path[k - 1][i]));
    sum += length[k];
  }
  std::vector<ArmMotion::Move> moves;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double share = sum > 0 ? length[k] / sum : 1.0 / (path.size() - 1);
    moves.push_back({path[k], gripper_m, std::max(1e-3, share * total_s), k + 1 == path.size()});
  }
  return moves;
}

// `pose` turned the least (in steps of a tenth of `max_turn_rad` either way, up to it) for the
// head camera to see all of `target` past the robot's own body (robots::SightBlockedBy): below
// the head, the tilting laser's housing hides what lies straight ahead. `pose` if no turn helps.
Pose2 ClearSightPose(const robots::ShellyParams& robot, const Pose2& pose,
                     const GraspTarget& target, double max_turn_rad) {
  const Eigen::Vector3d c = target.centroid_W;
  const Eigen::Vector2d along = (c.head<2>() - pose.position()).normalized();
  const Eigen::Vector3d side =
      0.5 * target.footprint_m.x() * Eigen::Vector3d(-along.y(), along.x(), 0);
  const std::array<Eigen::Vector3d, 4> points = {c, Eigen::Vector3d(c.x(), c.y(), target.top_z_m),
                                                 c + side, c - side};
  constexpr int kSteps = 10;
  for (int k = 0; k <= 2 * kSteps; ++k) {
    // 0, +1, -1, +2, -2, ... tenths.
    Pose2 turned = pose;
    turned.yaw_rad += ((k + 1) / 2) * (k % 2 ? 1.0 : -1.0) * max_turn_rad / kSteps;
    const Eigen::Isometry3d X_BW = turned.ToIsometry().inverse();
    bool clear = true;
    for (const auto& p_W : points)
      clear = clear && robots::SightBlockedBy(robot, X_BW * p_W, 0.01).empty();
    if (clear) return turned;
  }
  return pose;
}

// The obstacles with the object to grasp, its seen and completed surface in the octree: the
// arm's way to the pre-grasp must not sweep through it (only the way in goes between the
// fingers).
ArmObstacles WithTarget(const ArmObstacles& obstacles, const GraspTarget& target, double step_m) {
  ArmObstacles out = obstacles;
  const std::vector<Eigen::Vector3d> surface = target.SurfacePoints(step_m);
  out.points_W.insert(out.points_W.end(), surface.begin(), surface.end());
  return out;
}

}  // namespace

std::vector<ArmMotion::Move> ArmMotion::PathMoves(const ArmPath& path, double gripper_m) {
  std::vector<Move> moves;
  for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
    moves.push_back(
        {path.waypoints[k], gripper_m, path.durations_s[k - 1], k + 1 == path.waypoints.size()});
  }
  return moves;
}

void ArmMotion::Start(std::vector<Move> moves, const robots::ArmQ& from, double gripper_from_m,
                      double t) {
  moves_ = std::move(moves);
  index_ = 0;
  from_ = from;
  gripper_from_m_ = gripper_from_m;
  start_s_ = t;
}

bool ArmMotion::Tick(double t, double settle_s, Command* cmd) {
  const Move& m = moves_[index_];
  const double s = std::clamp((t - start_s_) / m.duration_s, 0.0, 1.0);
  cmd->arm_rad.resize(from_.size());
  for (Eigen::Index i = 0; i < from_.size(); ++i)
    cmd->arm_rad[i] = from_[i] + s * (m.q[i] - from_[i]);
  cmd->gripper_m = gripper_from_m_ + s * (m.gripper_m - gripper_from_m_);
  if (t - start_s_ < m.duration_s + (m.settle ? settle_s : 0.0)) return false;
  // This move is done.
  from_ = m.q;
  gripper_from_m_ = m.gripper_m;
  start_s_ = t;
  return ++index_ >= moves_.size();
}

BehaviourResult Grasp::Start(AgentContext& ctx, double t) {
  Knowledge& k = ctx.k;
  if (!k.found) return BehaviourResult::Failed("no_grasp: nothing was found to grasp");
  table_ = k.TableOf(k.graph.Targets(EdgeKind::kOn, k.found_node).empty()
                         ? NodeId{}
                         : k.graph.Targets(EdgeKind::kOn, k.found_node).front());
  const GraspParams& gp = ctx.params.grasp;
  const std::string completed = CompleteTarget(&*k.found, gp.completion_max_residual_m, &rng_);
  grasps_ = PlanGrasps(*k.found, k.grid, ctx.robot, k.estimate.position(), gp,
                       ctx.privileges.Has(Privilege::kGrasp));
  index_ = 0;
  attempts_ = 0;
  poses_tried_ = 0;
  if (grasps_.candidates.empty()) {
    return BehaviourResult::Failed((grasps_.ungraspable ? "ungraspable: " : "no_grasp: ") +
                                   grasps_.reason);
  }
  std::ostringstream detail;
  detail.precision(3);
  const GraspCandidate& best = grasps_.candidates[0];
  detail << grasps_.candidates.size() << " base poses; best " << best.site.width_m
         << " m across the fingers, pitched " << best.site.pitch_rad << " rad, "
         << best.site.offset_m << " m off centre"
         << (completed.empty() ? "; seen points only" : "; completed: " + completed);
  ctx.Log(t, EventType::kGraspPlan, table_, detail.str());
  return NextPose(ctx, t);
}

void Grasp::Abandon(AgentContext& ctx) {
  if (drive_) drive_->Abandon(ctx);
}

BehaviourResult Grasp::NextPose(AgentContext& ctx, double t) {
  const AgentParams& p = ctx.params;
  const OccupancyGrid& grid = ctx.k.grid;
  // The budget: max_grasp_attempts arm grasps, and three times as many base poses tried.
  const int max_poses = 3 * p.max_grasp_attempts;
  for (; index_ < grasps_.candidates.size(); ++index_) {
    if (attempts_ >= p.max_grasp_attempts || poses_tried_ >= max_poses) break;
    // Look first from behind the grasp pose, where the camera sees the tabletop.
    const Pose2& base = grasps_.candidates[index_].base;
    const Eigen::Vector2d back =
        base.position() -
        p.grasp_look_back_m * Eigen::Vector2d(std::cos(base.yaw_rad), std::sin(base.yaw_rad));
    const bool free = grid.Free(grid.ToCell(back)) && grid.SegmentFree(back, base.position());
    const Pose2 look =
        ClearSightPose(ctx.robot, free ? Pose2{back.x(), back.y(), base.yaw_rad} : base,
                       *ctx.k.found, p.grasp_look_turn_max_rad);
    drive_ =
        std::make_unique<Navigate>(Navigate::Goal{look, Navigate::Purpose::kGraspApproach, table_});
    if (drive_->Start(ctx, t).running()) {
      ++poses_tried_;
      step_ = Step::kApproach;
      return BehaviourResult::Running();
    }
  }
  drive_.reset();
  return BehaviourResult::Failed(
      "grasp_failed: " + std::to_string(attempts_) + " grasps tried from " +
      std::to_string(poses_tried_) + " base poses, " +
      std::to_string(grasps_.candidates.size() - std::min(index_, grasps_.candidates.size())) +
      " base poses left");
}

BehaviourResult Grasp::Tick(AgentContext& ctx, const Observation& obs, double dt, Command* cmd) {
  const double t = obs.stamp_s;
  switch (step_) {
    case Step::kApproach:
    case Step::kDriveIn: {
      const BehaviourResult r = drive_->Tick(ctx, obs, dt, cmd);
      if (r.running()) return r;
      if (r.status == BehaviourStatus::kFailed) {
        if (!r.logged) ctx.Log(t, EventType::kGraspFailed, table_, "grasp pose: " + r.reason);
        ++index_;
        return NextPose(ctx, t);
      }
      drive_.reset();
      step_ = step_ == Step::kApproach ? Step::kLook : Step::kAlign;
      step_start_s_ = t;
      *cmd = ctx.Hold();
      return BehaviourResult::Running();
    }
    case Step::kAlign: {
      // The drive stops within its tolerance; the grasp was chosen for the pose itself (the
      // 4-DOF's fingers close across the shoulder's heading to it).
      const AgentParams& p = ctx.params;
      const Pose2& now = ctx.k.estimate;
      *cmd = ctx.Hold();
      if (((station_.position() - now.position()).norm() < p.grasp_align_tolerance_m &&
           std::abs(WrapAngle(station_.yaw_rad - now.yaw_rad)) < p.grasp_align_tolerance_rad) ||
          t - step_start_s_ >= p.grasp_align_s) {
        return StartArm(ctx, obs, t);
      }
      KeepStation(ctx, cmd);
      return BehaviourResult::Running();
    }
    case Step::kLook:
      return Look(ctx, obs, t, cmd);
    case Step::kArm:
      cmd->head_pan_rad = ctx.k.head_pan_rad;
      cmd->head_tilt_rad = ctx.k.head_tilt_rad;
      {
        const bool done = arm_.Tick(t, ctx.params.arm_settle_s, cmd);
        KeepStation(ctx, cmd);
        if (ctx.privileges.Has(Privilege::kGrasp) && !attach_asked_ && arm_.move() >= close_move_) {
          // The open gripper is at the object: the magic grasp in place of the fingers' hold.
          attach_asked_ = true;
          attached_ = ctx.privileged->AttachToGripper();
          ctx.Log(t, EventType::kMagicGrasp, table_,
                  attached_ ? "attached (privileged)" : "nothing within reach (privileged)");
        }
        return done ? ArmDone(ctx, obs, t) : BehaviourResult::Running();
      }
    case Step::kRetract:
      // Empty-handed: back to the folded pose the way planned, then the next base pose (or the
      // end).
      cmd->head_pan_rad = ctx.k.head_pan_rad;
      cmd->head_tilt_rad = ctx.k.head_tilt_rad;
      if (!arm_.Tick(t, ctx.params.arm_settle_s, cmd)) {
        KeepStation(ctx, cmd);
        return BehaviourResult::Running();
      }
      if (!retract_failure_.empty()) return BehaviourResult::Failed(retract_failure_);
      ++index_;
      return NextPose(ctx, t);
  }
  return BehaviourResult::Running();
}

BehaviourResult Grasp::Look(AgentContext& ctx, const Observation& obs, double t, Command* cmd) {
  Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  // Look at the object again from here: it may have moved, and the estimate of the base pose is
  // better now than it was from the view pose.
  const Pose2 pose = k.estimate;
  const Eigen::Vector3d target_B = pose.ToIsometry().inverse() * k.found->centroid_W;
  const auto [pan, tilt] = robots::HeadLookAt(ctx.robot, target_B);
  k.head_pan_rad = pan;
  k.head_tilt_rad = tilt;
  *cmd = ctx.Hold();
  cmd->arm_rad[0] = ArmAsidePose(ctx.robot)[0];  // the folded arm swung aside, out of view
  const bool aside = std::abs(obs.joints.arm_rad[0] - cmd->arm_rad[0]) < 0.05;
  if (!obs.rgbd && t - step_start_s_ > p.look_timeout_s) {
    *cmd = ctx.Hold();
    std::ostringstream why;
    why << "no frame within " << p.look_timeout_s << " s";
    ctx.Log(t, EventType::kGraspFailed, table_, why.str());
    ++index_;
    return NextPose(ctx, t);
  }
  if (!obs.rgbd) {
    const bool settled = std::abs(obs.joints.head_pan_rad - pan) < p.head_tolerance_rad &&
                         std::abs(obs.joints.head_tilt_rad - tilt) < p.head_tolerance_rad;
    cmd->request_rgbd = t - step_start_s_ >= p.head_settle_s && settled && aside;
    return BehaviourResult::Running();
  }
  *cmd = ctx.Hold();
  perception::InspectParams params = p.inspect;
  params.use_attention = false;  // this close the table does not fit the frame
  const Eigen::Isometry3d X_WC = pose.ToIsometry() * obs.rgbd->X_BC;
  perception::SegmentedView view;
  if (ctx.privileges.Has(Privilege::kPerception)) {
    view.segmentation = ctx.See(*obs.rgbd, X_WC, k.RegionOf(table_), params).segmentation;
  } else {
    view = perception::SegmentView(*obs.rgbd, X_WC, k.RegionOf(table_), params);
  }
  // The nearest object; after a grasp that held nothing (the fingers may have pushed it) or a
  // slip, the nearest of its size within grasp_look_rematch_m.
  const bool again = attempts_ > 0 || k.regrasps > 0;
  const perception::ObjectCandidate* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  const double size = std::max(k.found->footprint_m.x(), k.found->height_m);
  for (const auto& o : view.segmentation.objects) {
    const double d = (o.centroid_W - k.found->centroid_W).head<2>().norm();
    const bool alike = std::abs(o.extent_m.maxCoeff() - size) <= p.grasp_look_size_tolerance * size;
    if (d < best_d && (d <= p.grasp_look_match_m || !again || alike)) best_d = d, best = &o;
  }
  const double match_m = again ? p.grasp_look_rematch_m : p.grasp_look_match_m;
  if (best) {
    const perception::TableRegion region = k.RegionOf(table_);
    const Eigen::Vector3d camera_W = X_WC.translation();
    obstacles_ = ObstaclesFromView(view, static_cast<int>(best - view.segmentation.objects.data()),
                                   p.arm_scene, &region, &camera_W, &rng_);
    DropOwnPoints(&obstacles_, ctx.robot, pose, robots::ArmQOf(obs.joints.arm_rad),
                  obs.joints.gripper_m, p.arm_scene.OwnPointsMargin());
  }
  if (best_d > match_m) {
    std::ostringstream why;
    why.precision(3);
    why << "the object is not where it was seen (" << view.segmentation.objects.size() << " objects"
        << (view.segmentation.plane_found ? "" : ", no table plane");
    if (best) {
      why << ", the nearest " << best_d << " m away at (" << best->centroid_W.x() << ", "
          << best->centroid_W.y() << ") vs (" << k.found->centroid_W.x() << ", "
          << k.found->centroid_W.y() << ")";
    }
    why << ")";
    ctx.Log(t, EventType::kGraspFailed, table_, why.str());
    ++index_;
    return NextPose(ctx, t);
  }
  const Eigen::Vector3d shift_W = best->centroid_W - k.found->centroid_W;
  k.found =
      GraspTarget::Of(*best, view.segmentation.plane_height_m, X_WC.translation(), p.grasp.voxel_m);
  const std::string completed = CompleteTarget(&*k.found, p.grasp.completion_max_residual_m, &rng_);
  std::string no_site;
  const auto site = ChooseSite(ctx, grasps_.candidates[index_], shift_W, &no_site);
  std::ostringstream detail;
  detail.precision(3);
  detail << "object " << best_d << " m from the sighting"
         << (completed.empty() ? "" : "; completed: " + completed);
  if (!site) {
    ctx.Log(t, EventType::kGraspFailed, table_, detail.str() + "; " + no_site);
    ++index_;
    return NextPose(ctx, t);
  }
  site_ = *site;
  detail << "; grasp " << site_.width_m << " m across, pitched " << site_.pitch_rad << " rad";
  ctx.Log(t, EventType::kGraspLook, table_, detail.str());
  // The grasp pose, facing the grasp where it is now.
  Pose2 base = grasps_.candidates[index_].base;
  const Eigen::Vector2d to = site_.tip_W.head<2>() - base.position();
  base.yaw_rad = std::atan2(to.y(), to.x());
  drive_ =
      std::make_unique<Navigate>(Navigate::Goal{base, Navigate::Purpose::kGraspApproach, table_});
  if (drive_->Start(ctx, t).running()) {
    station_ = base;
    step_ = Step::kDriveIn;
    return BehaviourResult::Running();
  }
  ++index_;
  return NextPose(ctx, t);
}

void Grasp::KeepStation(const AgentContext& ctx, Command* cmd) const {
  const AgentParams& p = ctx.params;
  ServoBase(ctx.k.estimate, station_, p.station_gain_per_s, p.station_max_speed_mps,
            p.station_max_yaw_rate_radps, cmd);
}

std::optional<GraspSite> Grasp::ChooseSite(AgentContext& ctx, const GraspCandidate& candidate,
                                           const Eigen::Vector3d& shift_W, std::string* why) {
  const GraspParams& gp = ctx.params.grasp;
  const GraspTarget& target = *ctx.k.found;
  const bool magic = ctx.privileges.Has(Privilege::kGrasp);
  GraspRejections rejected;
  const std::vector<Eigen::Vector3d> points = target.SurfacePoints(gp.voxel_m);
  std::vector<GraspSite> sites = SynthesizeGrasps(
      points, target.centroid_W, target.plane_height_m(), ctx.robot, gp, magic, &rejected);
  // The same approach: a heading within one step of it (the base stands for it), any pitch;
  // nearest the old tip moved with the object first.
  const Eigen::Vector3d tip = candidate.site.tip_W + shift_W;
  const double step = 2 * M_PI / gp.directions + 1e-9;
  std::vector<std::pair<double, GraspSite>> same;
  for (const GraspSite& s : sites) {
    if (std::abs(WrapAngle(s.azimuth_rad - candidate.site.azimuth_rad)) > step) {
      continue;
    }
    same.emplace_back((s.tip_W - tip).norm() + s.cost, s);
  }
  // The old grasp moved with the object, re-evaluated on what is seen now.
  if (auto again =
          ReevaluateGrasp(candidate.site, points, target.centroid_W, target.plane_height_m(),
                          candidate.site.azimuth_rad, ctx.robot, gp, magic, &rejected)) {
    same.emplace_back(again->cost, *again);
  }
  std::stable_sort(same.begin(), same.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (same.empty()) {
    *why = "no grasp of this approach fits what is seen now (" + rejected.Describe() + ")";
    return std::nullopt;
  }
  // The first whose approach and grasp are free of what the look saw, with open fingers.
  const ArmObstacles with_target = WithTarget(obstacles_, target, gp.voxel_m);
  std::map<std::string, int> contacts;  // why each grasp is not free
  for (const auto& [cost, s] : same) {
    Pose2 base = candidate.base;
    const Eigen::Vector2d to = s.tip_W.head<2>() - base.position();
    base.yaw_rad = std::atan2(to.y(), to.x());
    const GraspWaypoints w = ReachableGrasp(s, base, ctx.robot, gp);
    if (!w.ok) {
      ++contacts["out of the arm's reach"];
      continue;
    }
    if (!ctx.params.plan_arm) return s;
    std::string contact;
    ArmCollisionChecker at(ctx.robot, base, obstacles_, ctx.params.arm_scene.padding_m);
    at.SetGripper(ctx.robot.gripper_max_m);
    // Nor the arm behind the hand through the object (a lamp's shade over the grasp).
    ArmCollisionChecker goal(ctx.robot, base, with_target, ctx.params.arm_scene.padding_m);
    goal.SetGripper(ctx.robot.gripper_max_m);
    goal.SetArmOnly(true);
    if (PathFree(at, w.way_in, ctx.params.arm_plan.resolution_rad, &contact) &&
        PathFree(goal, w.way_in, ctx.params.arm_plan.resolution_rad, &contact)) {
      goal.SetArmOnly(false);
      // The pre-grasp is the planner's goal: free with padding, of the object too.
      if (goal.Free(w.pregrasp)) return s;
      contact = "the pre-grasp: " + goal.Contact(w.pregrasp);
    }
    ++contacts[contact];
  }
  std::ostringstream s;
  s << same.size() << " grasps of this approach, none free (";
  for (auto it = contacts.begin(); it != contacts.end(); ++it) {
    s << (it == contacts.begin() ? "" : ", ") << it->second << " " << it->first;
  }
  *why = s.str() + ")";
  return std::nullopt;
}

BehaviourResult Grasp::StartArm(AgentContext& ctx, const Observation& obs, double t) {
  Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  const Pose2 pose = k.estimate;
  // The grasp from where the base stopped: the shoulder's heading to it sets the fingers' (an
  // arm that turns its fingers keeps the grasp's own heading first). Failing that, the slabs
  // half a step either side.
  GraspRejections rejected;
  std::vector<double> headings = {ShoulderHeading(ctx.robot, pose, site_.tip_W)};
  if (TurnsFingersFor(ctx.robot, site_)) headings.insert(headings.begin(), site_.azimuth_rad);
  const std::vector<Eigen::Vector3d> points = k.found->SurfacePoints(p.grasp.voxel_m);
  std::optional<GraspSite> site;
  GraspWaypoints w;
  for (const double heading : headings) {
    const Eigen::Vector3d z_W = GripperRotation(heading, site_.pitch_rad).col(2);
    for (double dv : {0.0, 0.5, -0.5}) {
      GraspSite moved = site_;
      moved.tip_W += dv * p.grasp.slab_step_m * z_W;
      site = ReevaluateGrasp(moved, points, k.found->centroid_W, k.found->plane_height_m(), heading,
                             ctx.robot, p.grasp, ctx.privileges.Has(Privilege::kGrasp), &rejected);
      if (site) break;
    }
    w = site ? GraspArmWaypoints(*site, pose, ctx.robot, p.grasp) : GraspWaypoints{};
    if (w.ok) break;
  }
  if (!w.ok) {
    std::ostringstream off;
    off.precision(3);
    off << "; the shoulder's heading " << WrapAngle(headings.back() - site_.azimuth_rad)
        << " rad off the grasp's, the base " << (pose.position() - station_.position()).norm()
        << " m from its pose";
    ctx.Log(t, EventType::kGraspFailed, table_,
            (!site ? "the grasp does not fit from here (" + rejected.Describe() + ")"
                   : "out of the arm's reach from here") +
                off.str());
    ++index_;
    return NextPose(ctx, t);
  }
  held_ = HeldBoxOf(ctx.robot, pose, w.grasp, *k.found);
  const auto ready = ArmReadyPose(ctx.robot);
  const double open = ctx.robot.gripper_max_m;
  const robots::ArmQ from = robots::ArmQOf(obs.joints.arm_rad);
  std::vector<ArmMotion::Move> moves;
  if (p.plan_arm) {
    const std::string why = PlanArmMoves(ctx, pose, from, *site, w, &moves, t);
    if (!why.empty()) {
      ctx.Log(t, EventType::kGraspFailed, table_, why);
      ++index_;
      return NextPose(ctx, t);
    }
  } else {
    moves = {{ready, open, p.arm_move_s}, {w.pregrasp, open, p.arm_move_s}};
    for (const auto& m : AlongPath(w.way_in, open, p.arm_move_s)) moves.push_back(m);
    close_move_ = moves.size();
    moves.push_back({w.grasp, 0.0, p.gripper_close_s});
    for (const auto& m : AlongPath(w.way_up, 0.0, p.arm_move_s)) moves.push_back(m);
    moves.push_back({ready, 0.0, 2 * p.arm_move_s});
    carry_ = ready;
  }
  ++attempts_;
  station_ = pose;
  arm_.Start(std::move(moves), from, obs.joints.gripper_m, t);
  attach_asked_ = attached_ = false;
  step_ = Step::kArm;
  return BehaviourResult::Running();
}

std::string Grasp::PlanArmMoves(AgentContext& ctx, const Pose2& pose, const robots::ArmQ& from,
                                const GraspSite& site, const GraspWaypoints& w,
                                std::vector<ArmMotion::Move>* moves, double t) {
  const AgentParams& p = ctx.params;
  const GraspTarget& target = *ctx.k.found;
  const double open = ctx.robot.gripper_max_m;
  ArmCollisionChecker checker(ctx.robot, pose, obstacles_, p.arm_scene.padding_m);
  checker.SetGripper(open);
  // The way in with open fingers, exactly: the object itself is not an obstacle.
  const double step = p.arm_plan.resolution_rad;
  std::string contact;
  if (!PathFree(checker, w.way_in, step, &contact)) {
    return "the open hand's way in collides (" + contact + ")";
  }
  ArmCollisionChecker around(ctx.robot, pose, WithTarget(obstacles_, target, p.grasp.voxel_m),
                             p.arm_scene.padding_m);
  around.SetGripper(open);
  const ArmPath to = PlanArmPath(around, from, w.pregrasp, p.arm_plan);
  std::ostringstream detail;
  detail.precision(3);
  detail << "to the pre-grasp: " << ArmPlanStatusName(to.status) << ", " << to.waypoints.size()
         << " waypoints, " << to.plan_ms << " ms" << (to.direct ? ", direct" : "")
         << (to.contact.empty() ? "" : ", " + to.contact);
  if (!to.ok()) return "no collision-free arm path to the pre-grasp (" + detail.str() + ")";
  // Holding the object: its box in the gripper frame, shrunk so it may leave the table.
  checker.SetGripper(0.5 * site.width_m);
  checker.AttachBox(held_.X_GO, (held_.half_m - Eigen::Vector3d::Constant(0.005)).cwiseMax(0.005));
  if (!PathFree(*LiftChecker(ctx, pose, site, w.grasp), w.way_up, step, &contact)) {
    return "the lift collides (" + contact + ")";
  }
  // The carry pose: the ready pose, or farther out or higher if the object held there would
  // touch the robot (a long one, the tilting laser's housing). Carried nearer the head (0.18 m
  // out, 1.30 m up) the hand met no door frame on scene seeds 100..104, but three objects slipped
  // on the longer way up (5 of 25 delivered against 8).
  robots::ArmQ carry = ArmReadyPose(ctx.robot);
  double carry_forward = 0.26;
  for (const auto& [forward, height] : {std::pair{0.26, 1.22}, std::pair{0.34, 1.22},
                                        std::pair{0.42, 1.20}, std::pair{0.34, 1.30}}) {
    const auto q =
        robots::ArmInverseKinematics(ctx.robot, Eigen::Vector3d(forward, 0, height), M_PI / 2);
    if (q && checker.Free(*q)) {
      carry = *q;
      carry_forward = forward;
      break;
    }
  }
  const ArmPath back = PlanArmPath(checker, w.lift, carry, p.arm_plan.Holding());
  detail << "; back to the carry pose " << carry_forward
         << " m out: " << ArmPlanStatusName(back.status) << ", " << back.waypoints.size()
         << " waypoints, " << back.plan_ms << " ms" << (back.direct ? ", direct" : "")
         << (back.contact.empty() ? "" : ", " + back.contact);
  if (!back.ok()) return "no collision-free arm path back holding it (" + detail.str() + ")";
  ctx.Log(t, EventType::kArmPlan, table_, detail.str());
  carry_ = carry;
  // Each planned waypoint in its time; the way in and the lift no faster than arm_move_s.
  *moves = ArmMotion::PathMoves(to, open);
  const double way_in =
      std::max(p.arm_move_s, TimeArmPath({w.pregrasp, w.grasp}, ctx.robot, p.arm_plan)[0]);
  for (const auto& m : AlongPath(w.way_in, open, way_in)) moves->push_back(m);
  close_move_ = moves->size();
  moves->push_back({w.grasp, 0.0, p.gripper_close_s});
  const double way_up =
      std::max(p.arm_move_s, TimeArmPath({w.grasp, w.lift}, ctx.robot, p.arm_plan)[0]);
  for (const auto& m : AlongPath(w.way_up, 0.0, way_up)) moves->push_back(m);
  const auto carry_moves = ArmMotion::PathMoves(back, 0.0);
  moves->insert(moves->end(), carry_moves.begin(), carry_moves.end());
  return "";
}

std::unique_ptr<ArmCollisionChecker> Grasp::LiftChecker(const AgentContext& ctx, const Pose2& pose,
                                                        const GraspSite& site,
                                                        const robots::ArmQ& grasp) const {
  // A neighbour the held object already touches where it stands (a part of it segmented
  // apart, or an object standing against it) does not stop a straight lift, which parts from
  // it: such boxes are left out, one at a time.
  ArmObstacles parted = obstacles_;
  // Depth points inside the held object's box where it stands are its own (or what it leans
  // on).
  const Eigen::Isometry3d X_OW =
      (pose.ToIsometry() * robots::ArmForwardKinematics(ctx.robot, grasp) * held_.X_GO).inverse();
  std::erase_if(parted.points_W, [&](const Eigen::Vector3d& p_W) {
    return ((X_OW * p_W).cwiseAbs() - held_.half_m).maxCoeff() < 0.0;
  });
  constexpr const char* kHeld = "held object - ";
  for (;;) {
    auto checker = std::make_unique<ArmCollisionChecker>(ctx.robot, pose, parted,
                                                         ctx.params.arm_scene.padding_m);
    checker->SetGripper(0.5 * site.width_m);
    checker->AttachBox(held_.X_GO,
                       (held_.half_m - Eigen::Vector3d::Constant(0.005)).cwiseMax(0.005));
    const std::string contact = checker->Contact(grasp, false);
    const auto touched =
        contact.rfind(kHeld, 0) == 0
            ? std::find_if(parted.boxes.begin(), parted.boxes.end(),
                           [&](const auto& b) { return b.name == contact.substr(strlen(kHeld)); })
            : parted.boxes.end();
    if (touched == parted.boxes.end()) return checker;
    parted.boxes.erase(touched);
  }
}

BehaviourResult Grasp::ArmDone(AgentContext& ctx, const Observation& obs, double t) {
  Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  std::ostringstream detail;
  detail.precision(3);
  const auto& touch = obs.joints.finger_touch_n;
  detail << "fingers " << obs.joints.gripper_m << " m from the middle, pads " << touch[0] << " and "
         << touch[1] << " N";
  // Held: the fingers stopped apart and both pads touch it.
  const bool held =
      obs.joints.gripper_m >= p.min_grip_opening_m && std::min(touch[0], touch[1]) >= p.min_touch_n;
  if (ctx.privileges.Has(Privilege::kGrasp) ? attached_ : held) {
    k.graph.RemoveEdgesFrom(EdgeKind::kOn, k.found_node);
    k.graph.SetEdge(EdgeKind::kHolds, k.robot, k.found_node, 1.0, t);
    k.carry_arm_rad = carry_;
    k.held_box = held_;
    ctx.Log(t, EventType::kGrasped, table_, detail.str());
    return BehaviourResult::Succeeded("grasped");
  }
  ctx.Log(t, EventType::kGraspEmpty, table_, detail.str() + ": nothing held");
  // The arm folds first along a planned path (a jump of the position servos from the carry pose
  // to the folded one would sweep the hand through the tabletop); then the next pose, where the
  // look finds the object where it is now, or the end when no attempt is left.
  retract_failure_ = attempts_ >= p.max_grasp_attempts
                         ? "grasp_failed: " + std::to_string(attempts_) + " grasps held nothing"
                         : "";
  const robots::ArmQ from = robots::ArmQOf(obs.joints.arm_rad);
  std::vector<ArmMotion::Move> moves = {{ArmAsidePose(ctx.robot), 0.0, 2 * p.arm_move_s}};
  if (p.plan_arm) {
    ArmCollisionChecker checker(ctx.robot, k.estimate, obstacles_, p.arm_scene.padding_m);
    checker.SetGripper(0.0);
    const ArmPath path = PlanArmPath(checker, from, ArmAsidePose(ctx.robot), p.arm_plan);
    if (path.ok()) moves = ArmMotion::PathMoves(path, 0.0);
  }
  moves.push_back({robots::ArmFold(ctx.robot), 0.0, p.arm_move_s});
  station_ = k.estimate;
  arm_.Start(std::move(moves), from, obs.joints.gripper_m, t);
  step_ = Step::kRetract;
  return BehaviourResult::Running();
}

namespace {

// Where the finger tips go to hold the object over the palms at `palm_B` (base frame), the
// hand pointing down: its box's centre over them, its lowest corner (or the finger tips, if
// lower) `clearance_m` above them. None if the arm cannot reach.
std::optional<Eigen::Vector3d> ReleaseTip(const robots::ShellyParams& robot,
                                          const Eigen::Vector3d& palm_B,
                                          const std::optional<HeldBox>& held, double clearance_m) {
  Eigen::Vector3d tip = palm_B + Eigen::Vector3d(0, 0, clearance_m + 0.1);
  for (int iteration = 0; iteration < 5; ++iteration) {
    const auto q = robots::ArmInverseKinematics(robot, tip, M_PI / 2);
    if (!q) return std::nullopt;
    const Eigen::Isometry3d X_BG = robots::ArmForwardKinematics(robot, *q);
    Eigen::Vector3d centre = X_BG.translation();
    double lowest = X_BG.translation().z() - 0.01;
    if (held) {
      const Eigen::Isometry3d X_BO = X_BG * held->X_GO;
      centre = X_BO.translation();
      for (const Eigen::Vector3d& corner : BoxCorners(-held->half_m, held->half_m)) {
        lowest = std::min(lowest, (X_BO * corner).z());
      }
    }
    tip.head<2>() += palm_B.head<2>() - centre.head<2>();
    tip.z() += palm_B.z() + clearance_m - lowest;
  }
  return tip;
}

}  // namespace

BehaviourResult HandOver::Start(AgentContext& ctx, double t) {
  const Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  const auto& carry = k.carry_arm_rad;
  if (!k.caller) {
    // Nobody said where their hands are: hold the object out in front and let go.
    const auto out =
        robots::ArmInverseKinematics(ctx.robot, Eigen::Vector3d(0.5, 0.0, 1.0), M_PI / 2);
    const robots::ArmQ to = out ? *out : carry;
    const double move_s =
        std::max(p.arm_move_s, TimeArmPath({carry, to}, ctx.robot, p.arm_plan.Holding())[0]);
    arm_.Start({{to, 0.0, move_s}}, carry, 0.0, t);
    release_ = above_ = to;
    step_ = Step::kLower;
    return BehaviourResult::Running();
  }
  // The last stretch straight in, facing them: the base's planned path stops short of the hands,
  // which stick out above the base laser's plane.
  const Eigen::Vector2d u(std::cos(k.caller->facing_yaw_rad), std::sin(k.caller->facing_yaw_rad));
  const Eigen::Vector2d at = k.caller->palm_W.head<2>() + p.handover_reach_m * u;
  station_ = Pose2{at.x(), at.y(), WrapAngle(k.caller->facing_yaw_rad + M_PI)};
  step_ = Step::kDriveIn;
  step_start_s_ = t;
  return BehaviourResult::Running();
}

BehaviourResult HandOver::StartArm(AgentContext& ctx, double t) {
  const Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  const auto& carry = k.carry_arm_rad;
  const Eigen::Vector3d palm_B = k.estimate.ToIsometry().inverse() * k.caller->palm_W;
  const auto tip = ReleaseTip(ctx.robot, palm_B, k.held_box, p.handover_release_m);
  const auto release = tip ? robots::ArmInverseKinematics(ctx.robot, *tip, M_PI / 2) : std::nullopt;
  const auto above =
      tip ? robots::ArmInverseKinematics(
                ctx.robot, *tip + Eigen::Vector3d(0, 0, p.handover_retreat_m), M_PI / 2)
          : std::nullopt;
  if (!release || !above) {
    std::ostringstream why;
    why.precision(3);
    why << "person_unreachable: their palms " << palm_B.head<2>().norm() << " m from the base at "
        << palm_B.z() << " m are out of the arm's reach";
    return BehaviourResult::Failed(why.str());
  }
  release_ = *release, above_ = *above;
  const double over_s =
      std::max(p.arm_move_s, TimeArmPath({carry, above_}, ctx.robot, p.arm_plan.Holding())[0]);
  arm_.Start({{above_, 0.0, over_s}, {release_, 0.0, p.arm_move_s}}, carry, 0.0, t);
  step_ = Step::kLower;
  return BehaviourResult::Running();
}

BehaviourResult HandOver::Tick(AgentContext& ctx, const Observation& obs, double, Command* cmd) {
  Knowledge& k = ctx.k;
  const double t = obs.stamp_s;
  *cmd = Command{};
  cmd->head_pan_rad = k.head_pan_rad;
  cmd->head_tilt_rad = k.head_tilt_rad;
  const auto& p = ctx.params;
  if (step_ == Step::kBackOff) {
    // Away from the person before the arm folds, the open hand held high; straight back the way
    // the base came in.
    const Pose2& now = k.estimate;
    if ((station_.position() - now.position()).norm() < 0.03 ||
        t - step_start_s_ > p.handover_drive_in_s) {
      arm_.Start({{k.carry_arm_rad, ctx.robot.gripper_max_m, p.arm_move_s},
                  {robots::ArmFold(ctx.robot), 0.0, 2 * p.arm_move_s}},
                 above_, ctx.robot.gripper_max_m, t);
      step_ = Step::kRetreat;
      *cmd = ctx.Hold();
      cmd->arm_rad.assign(above_.begin(), above_.end());
      cmd->gripper_m = ctx.robot.gripper_max_m;
      return BehaviourResult::Running();
    }
    ServoBase(now, station_, p.station_gain_per_s, p.handover_drive_in_mps, 0.3, cmd);
    cmd->arm_rad.assign(above_.begin(), above_.end());
    cmd->gripper_m = ctx.robot.gripper_max_m;
    return BehaviourResult::Running();
  }
  if (step_ == Step::kDriveIn) {
    // Servo to the hand-over pose, slowly; hold the arm where it carries.
    const Pose2& now = k.estimate;
    const Eigen::Vector2d e_W = station_.position() - now.position();
    const double yaw_error = WrapAngle(station_.yaw_rad - now.yaw_rad);
    if (e_W.norm() < 0.02 && std::abs(yaw_error) < 0.03) {
      *cmd = ctx.Hold();
      return StartArm(ctx, t);
    }
    if (t - step_start_s_ > p.handover_drive_in_s) {
      std::ostringstream why;
      why.precision(3);
      why << "person_unreachable: the base stopped " << e_W.norm()
          << " m short of the hand-over pose";
      return BehaviourResult::Failed(why.str());
    }
    ServoBase(now, station_, p.station_gain_per_s, p.handover_drive_in_mps, 0.3, cmd);
    cmd->arm_rad.assign(k.carry_arm_rad.begin(), k.carry_arm_rad.end());
    cmd->gripper_m = 0.0;
    return BehaviourResult::Running();
  }
  const bool done = arm_.Tick(t, p.arm_settle_s, cmd);
  // Over the palms and coming down: the person may take it before the hand opens, and the
  // pads' silence is no slip.
  if (step_ == Step::kLower && k.caller) k.letting_go = true;
  if (!done) return BehaviourResult::Running();
  const double open = ctx.robot.gripper_max_m;
  if (step_ == Step::kRetreat) return BehaviourResult::Succeeded("handed over");
  if (step_ == Step::kRise) {
    // Risen over the palms: the base backs off, then the arm folds.
    const Pose2& now = k.estimate;
    const Eigen::Vector2d back(std::cos(now.yaw_rad), std::sin(now.yaw_rad));
    const Eigen::Vector2d to = now.position() - p.handover_back_off_m * back;
    station_ = Pose2{to.x(), to.y(), now.yaw_rad};
    step_ = Step::kBackOff;
    step_start_s_ = t;
    return BehaviourResult::Running();
  }
  if (step_ == Step::kLower) {
    // Over the palms: the hand opens.
    k.letting_go = true;
    if (ctx.privileges.Has(Privilege::kGrasp)) ctx.privileged->ReleaseFromGripper();
    arm_.Start({{release_, open, p.gripper_close_s}}, release_, 0.0, t);
    step_ = Step::kOpen;
    return BehaviourResult::Running();
  }
  // The hand is open over the palms: the person has it. The arm rises; the base backs off and the
  // arm folds.
  k.letting_go = false;
  k.graph.RemoveEdgesFrom(EdgeKind::kHolds, k.robot);
  k.graph.SetEdge(EdgeKind::kHolds, k.person, k.found_node, 1.0, t);
  k.held_box.reset();
  ctx.Log(t, EventType::kHandOver, -1, k.request.label);
  arm_.Start({{above_, open, p.arm_move_s}}, release_, open, t);
  step_ = Step::kRise;
  return BehaviourResult::Running();
}

}  // namespace seekbench::planning
