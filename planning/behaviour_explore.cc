// Explore: the frontiers of the known space.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "planning/behaviours.h"

namespace seekbench::planning {

BehaviourResult Explore::Start(AgentContext& ctx, double t) {
  drive_.reset();
  looking_ = false;
  start_s_ = t;
  if (!ctx.k.scanned) return BehaviourResult::Running();  // nothing to explore before a scan
  return Choose(ctx, t);
}

BehaviourResult Explore::Choose(AgentContext& ctx, double t) {
  Knowledge& k = ctx.k;
  for (;;) {
    const std::vector<Frontier> frontiers =
        FindFrontiers(k.grid, k.estimate.position(), k.frontier_blacklist, ctx.params.frontier);
    if (frontiers.empty()) {
      ctx.Log(t, EventType::kFrontierDone, -1, "no reachable frontier left");
      k.frontiers_exhausted = true;
      return BehaviourResult::Failed("no reachable frontier left", true);
    }
    const Frontier& f = frontiers.front();
    // Face the unknown: the base turns toward it on the way, and the head camera with it.
    const Pose2 goal{f.goal_W.x(), f.goal_W.y(), std::atan2(f.unknown_dir.y(), f.unknown_dir.x())};
    drive_ = std::make_unique<Navigate>(Navigate::Goal{goal, Navigate::Purpose::kExplore, -1});
    if (drive_->Start(ctx, t).running()) {
      std::ostringstream detail;
      detail.precision(3);
      detail << "frontier at (" << f.goal_W.x() << ", " << f.goal_W.y() << "), " << f.cells
             << " cells, path " << f.distance_m << " m; " << frontiers.size() << " frontiers";
      ctx.Log(t, EventType::kExplore, -1, detail.str());
      return BehaviourResult::Running();
    }
    drive_.reset();
    k.frontier_blacklist.push_back(f.goal_W);
  }
}

void Explore::Abandon(AgentContext& ctx) {
  if (drive_) drive_->Abandon(ctx);
}

BehaviourResult Explore::Tick(AgentContext& ctx, const Observation& obs, double dt, Command* cmd) {
  Knowledge& k = ctx.k;
  const double t = obs.stamp_s;
  *cmd = ctx.Hold();
  if (looking_) return BehaviourResult::Succeeded("looked");  // the frame came with this tick
  if (!drive_) {
    if (!k.scanned && t - start_s_ > ctx.params.look_timeout_s) {
      return BehaviourResult::Failed("no base scan to explore from");
    }
    if (!k.scanned) return BehaviourResult::Running();
    const BehaviourResult r = Choose(ctx, t);
    if (!r.running()) return r;
  }
  const Pose2& goal = drive_->goal().pose;
  if (!NearFrontier(k.grid, goal.position(), ctx.params.frontier.reach_m + 0.05)) {
    drive_->Abandon(ctx);  // explored before the robot got there
    return BehaviourResult::Succeeded("explored on the way");
  }
  const BehaviourResult r = drive_->Tick(ctx, obs, dt, cmd);
  if (r.running()) return r;
  if (r.status == BehaviourStatus::kFailed) {
    if (drive_->end() == Navigate::End::kBlocked) {
      return BehaviourResult::Succeeded("path blocked");  // the nearest may be another now
    }
    if (!r.logged) ctx.Log(t, EventType::kUnreachable, -1, "frontier: " + r.reason);
    k.frontier_blacklist.push_back(goal.position());
    return BehaviourResult::Failed(r.reason, true);
  }
  // There: look from here before choosing again.
  k.frontier_blacklist.push_back(goal.position());
  k.detect_pending = true;
  *cmd = ctx.Hold();  // still, the frame asked for
  cmd->request_rgbd = true;
  looking_ = true;
  return BehaviourResult::Running();
}

}  // namespace seekbench::planning
