// Explore (frontiers of the known space) and AskPolicy (which table next).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "planning/behaviours.h"
#include "planning/request.h"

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
  *cmd = ctx.Hold();
  cmd->request_rgbd = true;
  looking_ = true;
  return BehaviourResult::Running();
}

BehaviourResult AskPolicy::Start(AgentContext& ctx, double t) {
  Knowledge& k = ctx.k;
  const PathPlanParams& plan = ctx.params.plan;
  SearchContext sc;
  sc.map = &k.map;
  sc.query = k.request.label;
  sc.robot = k.estimate;
  sc.unvisited = k.Candidates();
  if (sc.unvisited.empty()) return BehaviourResult::Failed("no table left to ask about");
  sc.path_from_robot = [&](int i) {
    return k.PathLength(k.estimate.position(), k.ApproachPose(i).position(), plan);
  };
  k.RefreshTableDistances(plan);  // a door closed or opened, or a table was found, since
  sc.path_between = [&](int i, int j) { return k.table_distance[i][j]; };
  AddSemantics(k, words_, &sc);
  std::string note;
  sc.note = &note;
  int next = -1;
  std::string who = policy_->name();
  if (ctx.privileges.Has(Privilege::kTargetTable)) {
    // The ablation's swap: the table that holds the object, while it is a candidate.
    const std::optional<int> target = ctx.privileged->TargetTable(k.request.label);
    if (target &&
        std::find(sc.unvisited.begin(), sc.unvisited.end(), *target) != sc.unvisited.end()) {
      next = *target;
      who = "target_table (privileged)";
    }
  }
  if (next < 0) next = policy_->Next(sc, rng_);
  if (!note.empty()) ctx.Log(t, EventType::kFallback, next, note);
  k.graph.RemoveEdgesFrom(EdgeKind::kBelievedAt, k.sought);
  k.graph.SetEdge(EdgeKind::kBelievedAt, k.sought, k.table_nodes[next], 1.0, t);
  ctx.Log(t, EventType::kAskOracle, next, who);
  return BehaviourResult::Succeeded("asked");
}

BehaviourResult AskPolicy::Tick(AgentContext& ctx, const Observation&, double, Command* cmd) {
  *cmd = ctx.Hold();
  return BehaviourResult::Succeeded("asked");  // done at the start
}

}  // namespace seekbench::planning
