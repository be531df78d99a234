// AskPolicy: which table next, from the search policy (or, privileged, the target's table).
#include <algorithm>

#include "planning/behaviours.h"
#include "planning/request.h"

namespace seekbench::planning {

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
