// Navigate: a drive on the occupancy grid, with replanning, recovery and a time budget.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "planning/behaviours.h"
#include "planning/grasp_synthesis.h"
#include "planning/path_planner.h"
#include "planning/updaters.h"

namespace seekbench::planning {
namespace {

EventType StartEvent(Navigate::Purpose p) {
  switch (p) {
    case Navigate::Purpose::kView:
      return EventType::kChoose;
    case Navigate::Purpose::kSecondView:
      return EventType::kSecondView;
    case Navigate::Purpose::kWander:
      return EventType::kWander;
    case Navigate::Purpose::kGraspApproach:
      return EventType::kGraspApproach;
    case Navigate::Purpose::kPerson:
      return EventType::kGoToPerson;
    case Navigate::Purpose::kExplore:
      return EventType::kExplore;  // Explore logs its own
  }
  return EventType::kChoose;
}

// Whether the hand and what it holds at the carry pose (the corners of their boxes) keep
// `margin_m` off the map's walls at base pose `at`, none beyond a wall. Only what stands out
// past the base counts: the base itself keeps off walls by the grid's inflation.
std::function<bool(const Pose2&)> CarryTurnGuard(const Knowledge& k,
                                                 const robots::ShellyParams& robot,
                                                 double margin_m) {
  if (!k.held_box || margin_m < 0) return {};
  const Eigen::Isometry3d X_BG = robots::ArmForwardKinematics(robot, k.carry_arm_rad);
  std::vector<Eigen::Vector2d> out_B;
  auto add_box = [&](const Eigen::Isometry3d& X_BF, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi) {
    for (const Eigen::Vector3d& corner : BoxCorners(lo, hi)) {
      const Eigen::Vector2d xy = (X_BF * corner).head<2>();
      if (xy.norm() + margin_m > robot.base_radius_m) out_B.push_back(xy);
    }
  };
  add_box(X_BG * k.held_box->X_GO, -k.held_box->half_m, k.held_box->half_m);
  add_box(X_BG, Eigen::Vector3d(-robot.hand_m, -robot.hand_half_m.y(), -robot.hand_half_m.z()),
          Eigen::Vector3d(0, robot.hand_half_m.y(), robot.hand_half_m.z()));
  if (out_B.empty()) return {};
  const OccupancyGrid* grid = &k.grid;
  return [grid, out_B, margin_m](const Pose2& at) {
    const Eigen::Isometry2d X_WB =
        Eigen::Translation2d(at.position()) * Eigen::Rotation2Dd(at.yaw_rad);
    for (const auto& c : out_B) {
      const Eigen::Vector2d c_W = X_WB * c;
      if (grid->WallGap(c_W) < margin_m || grid->CrossesWall(at.position(), c_W)) return false;
    }
    return true;
  };
}

}  // namespace

bool Navigate::searching() const {
  return goal_.purpose == Purpose::kView || goal_.purpose == Purpose::kSecondView ||
         goal_.purpose == Purpose::kWander || goal_.purpose == Purpose::kExplore;
}

BehaviourResult Navigate::Start(AgentContext& ctx, double t) {
  end_ = End::kRunning;
  if (goal_.arrive_within_m > 0 &&
      (ctx.k.estimate.position() - goal_.pose.position()).norm() < goal_.arrive_within_m) {
    end_ = End::kArrived;
    return BehaviourResult::Succeeded("arrived");
  }
  if (!Drive(ctx, t, "")) return Fail(ctx, End::kNoPath, "no path", true);
  return BehaviourResult::Running();
}

bool Navigate::Drive(AgentContext& ctx, double t, const std::string& why) {
  Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  const bool replan = !why.empty();
  const PlanResult plan = PlanPath(k.grid, k.estimate.position(), goal_.pose.position(), p.plan);
  if (plan.status != PlanStatus::kOk) {
    ctx.Log(t, EventType::kUnreachable, goal_.table,
            (replan ? why + "; replanning: " : std::string()) + PlanStatusName(plan.status));
    return false;
  }
  if (replan) {
    std::ostringstream detail;
    detail.precision(3);
    detail << why << "; new path " << plan.length_m << " m";
    ctx.Log(t, EventType::kReplan, goal_.table, detail.str());
  }
  replans_ = recoveries_ = 0;
  ctx.follower.SetPath(plan.waypoints, goal_.pose.yaw_rad);
  ctx.follower.SetFaceTravel(k.Holding() ? p.carry_face_travel_m : 0.0);
  ctx.follower.SetTurnGuard(k.Holding() ? CarryTurnGuard(k, ctx.robot, p.carry_turn_margin_m)
                                        : std::function<bool(const Pose2&)>{});
  grid_revision_ = k.grid_revision;
  budget_s_ = p.nav_timeout_factor * (plan.length_m / p.follower.max_speed_mps + 5.0);
  start_s_ = t;
  anchor_ = k.estimate.position();
  anchor_s_ = t;
  recovering_ = false;
  k.head_pan_rad = 0.0;
  k.head_tilt_rad = 0.35;
  if (!replan && goal_.purpose != Purpose::kExplore) {
    std::ostringstream detail;
    detail << "path " << plan.length_m << " m";
    ctx.Log(t, StartEvent(goal_.purpose), goal_.purpose == Purpose::kPerson ? -1 : goal_.table,
            detail.str());
  }
  return true;
}

BehaviourResult Navigate::Replan(AgentContext& ctx, double t, const std::string& why) {
  const double remaining = std::max(0.0, budget_s_ - (t - start_s_));
  const int recoveries = recoveries_, replans = replans_;
  if (!Drive(ctx, t, why)) return Fail(ctx, End::kNoPath, "no path", true);
  recoveries_ = recoveries, replans_ = replans;
  budget_s_ += remaining;  // the new path's drive time, and what was left of the old
  return BehaviourResult::Running();
}

BehaviourResult Navigate::Fail(AgentContext& ctx, End end, const std::string& why, bool logged) {
  ctx.follower.Stop();
  end_ = end;
  return BehaviourResult::Failed(why, logged);
}

void Navigate::Abandon(AgentContext& ctx) {
  ctx.follower.Stop();
  ctx.k.glimpse_pending = false;
}

BehaviourResult Navigate::Tick(AgentContext& ctx, const Observation& obs, double dt, Command* cmd) {
  Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  const double t = obs.stamp_s;
  const Pose2 pose = k.estimate;
  *cmd = ctx.Hold();
  // What was sensed since the path was planned may block it.
  if (!recovering_ && ctx.follower.active() && k.grid_revision != grid_revision_) {
    grid_revision_ = k.grid_revision;
    if (const auto blocked = PathBlockedAt(ctx)) {
      std::ostringstream detail;
      detail.precision(3);
      detail << "path blocked at (" << blocked->x() << ", " << blocked->y() << ")";
      if (goal_.purpose == Purpose::kExplore) return Fail(ctx, End::kBlocked, detail.str());
      ctx.follower.Stop();
      if (++replans_ > p.max_replans) {
        return Fail(ctx, End::kTooManyReplans, detail.str() + "; too many replans");
      }
      const BehaviourResult r = Replan(ctx, t, detail.str());
      if (!r.running()) return r;
    }
  }
  if (recovering_) {
    if (t - start_s_ >= p.backoff_s) return Replan(ctx, t, "after backing off");
    cmd->vx_mps = 0.15 * backoff_dir_B_.x();
    cmd->vy_mps = 0.15 * backoff_dir_B_.y();
    *cmd = ctx.Guard(*cmd);
    return BehaviourResult::Running();
  }
  // Cautious where the laser sees something close to the footprint ahead (in the half plane the
  // base last moved toward).
  bool near = false;
  const double speed = last_v_B_.norm();
  for (const auto& q : k.scan_B) {
    near = near || (q.norm() - ctx.robot.base_radius_m < p.cautious_distance_m &&
                    (speed < 0.05 || q.dot(last_v_B_) > 0.0));
  }
  ctx.follower.SetCautious(near);
  const bool look = (searching() && p.glimpses) || ctx.learning;  // glimpse at tables in view
  if (look && obs.rgbd && k.glimpse_pending) {
    k.glimpse_pending = false;
    const std::string doing = goal_.purpose == Purpose::kExplore
                                  ? "exploring"
                                  : "driving to table " + k.map.tables.at(goal_.table).name;
    if (Glimpse(ctx, obs, pose, t, goal_.table, doing)) return BehaviourResult::Running();
  }
  *cmd = ctx.Guard(ctx.follower.Update(pose, dt));
  last_v_B_ = Eigen::Vector2d(cmd->vx_mps, cmd->vy_mps);
  cmd->head_pan_rad = k.head_pan_rad;
  cmd->head_tilt_rad = k.head_tilt_rad;
  ctx.SetArm(cmd);
  if (look && !k.glimpse_pending && !GlimpseTables(ctx, obs, pose, t, goal_.table).empty()) {
    cmd->request_rgbd = true;
    k.glimpse_pending = true;
  }
  if (searching() && !k.map.complete && !k.detect_pending &&
      t - k.last_detect_s >= p.detect_period_s) {
    cmd->request_rgbd = true;
    k.detect_pending = true;
  }
  if (ctx.follower.arrived()) {
    k.glimpse_pending = k.detect_pending = false;
    end_ = End::kArrived;
    if (goal_.purpose == Purpose::kView && !ctx.learning) {
      ctx.Log(t, EventType::kArrived, goal_.table);
    }
    return BehaviourResult::Succeeded("arrived");
  }
  if (t - start_s_ > budget_s_) {
    *cmd = ctx.Hold();
    return Fail(ctx, End::kTimedOut, "navigation timed out");
  }
  if (t - anchor_s_ >= p.stuck_window_s) {
    const bool stuck =
        (pose.position() - anchor_).norm() < p.stuck_distance_m &&
        (ctx.follower.path().back() - pose.position()).norm() > 2 * p.follower.goal_tolerance_m;
    anchor_ = pose.position();
    anchor_s_ = t;
    if (stuck) {
      ctx.follower.Stop();
      *cmd = ctx.Hold();
      if (++recoveries_ > p.max_recoveries) return Fail(ctx, End::kStuck, "stuck");
      // Back away from the nearest thing the laser sees.
      Eigen::Vector2d nearest(1, 0);
      double best = std::numeric_limits<double>::infinity();
      for (const auto& q : k.scan_B) {
        if (q.norm() < best) best = q.norm(), nearest = q;
      }
      backoff_dir_B_ = -nearest.normalized();
      ctx.Log(t, EventType::kRecovery, goal_.table, "stuck; backing off");
      recovering_ = true;
      start_s_ = t;  // the drive's clock restarts with the recovery
    }
  }
  return BehaviourResult::Running();
}

std::optional<Eigen::Vector2d> Navigate::PathBlockedAt(const AgentContext& ctx) const {
  const OccupancyGrid& grid = ctx.k.grid;
  const auto& path = ctx.follower.path();
  const double step = 0.5 * grid.resolution();
  for (std::size_t i = ctx.follower.segment(); i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a = path[i], b = path[i + 1];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int s = 0; s <= n; ++s) {
      const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(s) / n);
      const Eigen::Vector2i c = grid.ToCell(q);
      // Only what the laser saw blocks a path planned on the prior map.
      if (!grid.Free(c) && (ctx.k.estimate.position() - q).norm() > 0.05) {
        bool seen = false;
        const int r = static_cast<int>(std::ceil(0.35 / grid.resolution()));
        for (int dy = -r; dy <= r && !seen; ++dy)
          for (int dx = -r; dx <= r && !seen; ++dx)
            seen = grid.SeenObstacle(c + Eigen::Vector2i(dx, dy));
        if (seen) return q;
      }
    }
  }
  return std::nullopt;
}

}  // namespace seekbench::planning
