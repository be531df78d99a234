#include "planning/executive.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "planning/updaters.h"

namespace seekbench::planning {
namespace {

bool IsNavigation(ActionKind k) {
  return k == ActionKind::kGoToRoom || k == ActionKind::kGoToContainer ||
         k == ActionKind::kGoToPerson;
}

std::unique_ptr<Behaviour> MakeAskPolicy(const BehaviourArgs& a) {
  return std::make_unique<AskPolicy>(a.policy, a.rng, a.words);
}

std::unique_ptr<Behaviour> MakeExplore(const BehaviourArgs&) { return std::make_unique<Explore>(); }

std::unique_ptr<Behaviour> MakeInspect(const BehaviourArgs& a) {
  const int table = a.ctx.k.TableOf(a.plan.actions.front().target);
  if (table < 0) throw std::logic_error("inspect: the plan's container is no table of the map");
  return std::make_unique<Inspect>(table);
}

std::unique_ptr<Behaviour> MakeGrasp(const BehaviourArgs& a) {
  return std::make_unique<Grasp>(a.rng->Child("grasp"));
}

std::unique_ptr<Behaviour> MakeHandOver(const BehaviourArgs&) {
  return std::make_unique<HandOver>();
}

// A run of navigation actions is one drive, to where the action after it takes place: a
// container's first view to inspect or verify there, the person to hand over to. The metric
// path planner crosses the rooms the symbolic plan names. A grasp approaches its own base poses.
std::unique_ptr<Behaviour> MakeNavigate(const BehaviourArgs& a) {
  const Knowledge& k = a.ctx.k;
  const TaskAction& acting = ActingAction(a.plan);
  switch (acting.kind) {
    case ActionKind::kInspectContainer:
    case ActionKind::kVerifyObject: {
      const int table = k.TableOf(acting.target);
      if (table < 0) throw std::logic_error("navigate: the plan's container is no table");
      return std::make_unique<Navigate>(
          Navigate::Goal{k.ApproachPose(table), Navigate::Purpose::kView, table});
    }
    case ActionKind::kGrasp:
      return std::make_unique<Grasp>(a.rng->Child("grasp"));
    case ActionKind::kHandOver: {
      if (k.caller) {
        // Facing the person, short of the hand-over pose by handover_approach_m (HandOver
        // drives in).
        const Eigen::Vector2d u(std::cos(k.caller->facing_yaw_rad),
                                std::sin(k.caller->facing_yaw_rad));
        const Eigen::Vector2d at =
            k.caller->palm_W.head<2>() +
            (a.ctx.params.handover_reach_m + a.ctx.params.handover_approach_m) * u;
        return std::make_unique<Navigate>(Navigate::Goal{
            Pose2{at.x(), at.y(), std::remainder(k.caller->facing_yaw_rad + M_PI, 2 * M_PI)},
            Navigate::Purpose::kPerson, -1});
      }
      const Eigen::Vector2d p = k.graph.node(acting.target).position_W.head<2>();
      return std::make_unique<Navigate>(Navigate::Goal{Pose2{p.x(), p.y(), k.estimate.yaw_rad},
                                                       Navigate::Purpose::kPerson, -1, 0.5});
    }
    default:
      throw std::logic_error(std::string("navigate: nothing to drive to for ") +
                             ActionKindName(acting.kind));
  }
}

}  // namespace

const TaskAction& ActingAction(const TaskPlan& plan) {
  for (const TaskAction& a : plan.actions) {
    if (!IsNavigation(a.kind)) return a;
  }
  return plan.actions.back();
}

const std::vector<BehaviourRow>& BehaviourTable() {
  static const std::vector<BehaviourRow> table = {
      {ActionKind::kAskOracle, "ask_policy",
       "asks the search policy which table next; the answer becomes the belief", &MakeAskPolicy},
      {ActionKind::kGoToRoom, "navigate",
       "one drive through the rooms to where the next acting action takes place", &MakeNavigate},
      {ActionKind::kGoToContainer, "navigate",
       "drives to the container's first view (before a grasp: the grasp's own approach)",
       &MakeNavigate},
      {ActionKind::kInspectContainer, "inspect",
       "aims, captures, recognizes; looks again from another side where only likely", &MakeInspect},
      {ActionKind::kVerifyObject, "inspect",
       "looks again at a container where the object was seen before", &MakeInspect},
      {ActionKind::kGrasp, "grasp",
       "base poses, a look from behind one, the arm's moves, a check that it holds", &MakeGrasp},
      {ActionKind::kGoToPerson, "navigate", "drives to the person", &MakeNavigate},
      {ActionKind::kHandOver, "hand_over", "holds the object out and lets go", &MakeHandOver},
      {ActionKind::kExplore, "explore", "drives to the nearest frontier and looks from there",
       &MakeExplore},
  };
  return table;
}

Executive::Executive(AgentContext* ctx, SearchPolicy* policy, Rng* rng,
                     std::vector<BehaviourRow> table)
    : ctx_(ctx), table_(std::move(table)), policy_(policy), rng_(rng) {}

void Executive::Stop() {
  if (running_) running_->Abandon(*ctx_);
  running_.reset();
  ctx_->follower.Stop();
}

void Executive::StartQuery() {
  Stop();
  Knowledge& k = ctx_->k;
  WorldModel& g = k.graph;
  // A new query: the sought object is believed nowhere yet; no table is searched.
  g.mutable_node(k.sought).label = k.request.label;
  g.RemoveEdgesFrom(EdgeKind::kBelievedAt, k.sought);
  for (NodeId n : k.table_nodes) g.mutable_node(n).searched = false;
  k.ResetReach();
  for (NodeId o : g.Nodes(NodeKind::kObject)) {
    g.mutable_node(o).verified = false;
    if (!ctx_->params.remember_sightings) g.RemoveEdgesFrom(EdgeKind::kOn, o);
  }
  g.RemoveEdgesFrom(EdgeKind::kHolds, k.robot);
  g.RemoveEdgesFrom(EdgeKind::kHolds, k.person);
  g.RemoveEdgesFrom(EdgeKind::kAt, k.robot);
  k.found.reset();
  k.found_node = NodeId{};
  k.sightings.clear();
  k.hold_lost_since_s = -1.0;
  k.slipped.clear();
  k.held_box.reset();
  k.grasped_from = NodeId{};
  k.regrasps = 0;
  k.first_slip.clear();
  k.letting_go = false;
  k.glimpse_pending = false;
  k.frontiers_exhausted = false;
  failure_.clear();
  plan_text_.clear();
  ctx_->learning = false;
  state_ = QueryState::kSearching;
  revision_ = k.revision;
}

void Executive::StartPassiveLearning(double until_s, Rng wander_rng) {
  Stop();
  Knowledge& k = ctx_->k;
  for (NodeId n : k.table_nodes) k.graph.mutable_node(n).searched = false;
  k.ResetReach();
  k.glimpse_pending = false;
  learn_until_s_ = until_s;
  wander_rng_ = wander_rng;
  wander_table_ = -1;
  wander_inspect_ = false;
  ctx_->learning = true;
  state_ = QueryState::kLearning;
}

void Executive::EndLearningIfDue(double t) {
  if (state_ != QueryState::kLearning || t < learn_until_s_) return;
  Stop();
  ctx_->learning = false;
  state_ = QueryState::kIdle;
  const Knowledge& k = ctx_->k;
  std::ostringstream detail;
  detail << k.learned.size() << " pictures; per table:";
  for (int i = 0; i < k.memory.containers(); ++i)
    detail << " " << k.map.tables[i].name << " " << k.memory.Images(i).size();
  ctx_->Log(t, EventType::kPassiveDone, -1, detail.str());
}

TaskPlan Executive::Plan() const {
  const Knowledge& k = ctx_->k;
  DeliveryGoal goal{k.request.label, k.person};
  goal.deliver = ctx_->params.deliver;
  goal.can_explore = !k.map.complete && !k.frontiers_exhausted;
  return PlanDelivery(k.graph, goal);
}

Executive::Serving Executive::Served(const TaskPlan& plan) {
  const TaskAction& a = ActingAction(plan);
  return Serving{a.kind, a.target};
}

std::unique_ptr<Behaviour> Executive::Make(const TaskPlan& plan) {
  const ActionKind kind = plan.actions.front().kind;
  for (const BehaviourRow& row : table_) {
    if (row.action != kind) continue;
    auto b = row.make(BehaviourArgs{*ctx_, plan, policy_, rng_, words_});
    // A navigation before a grasp is the grasp's own approach.
    running_name_ =
        kind == ActionKind::kGoToContainer && ActingAction(plan).kind == ActionKind::kGrasp
            ? "grasp"
            : row.behaviour;
    return b;
  }
  throw std::logic_error(std::string("no behaviour runs ") + ActionKindName(kind));
}

void Executive::Fail(double t, const std::string& code, const std::string& detail) {
  Stop();
  failure_ = code + ": " + detail;
  state_ = QueryState::kFailed;
  ctx_->Log(t, EventType::kFailed, ctx_->k.TableOf(serving_.target), failure_);
}

bool Executive::Decide(double t) {
  if (state_ == QueryState::kLearning) return DecideLearning(t);
  Knowledge& k = ctx_->k;
  // Each round either ends the query, starts a behaviour, or changes the world model (an
  // answer of the policy, a table dropped), so the rounds are bounded by a few per table.
  for (std::size_t round = 0; round <= 3 * k.map.tables.size() + 4; ++round) {
    revision_ = k.revision;
    const TaskPlan plan = Plan();
    NodeId container;
    BeliefAbout(k.graph, k.request.label, &container);
    const int table = k.TableOf(container);
    if (plan.status == TaskPlanStatus::kUnreachable) {
      if (table < 0) {
        Fail(t, "person_unreachable", plan.reason);
        return false;
      }
      ctx_->Log(t, EventType::kUnreachable, table, plan.reason);
      k.graph.RemoveEdgesFrom(EdgeKind::kBelievedAt, k.sought);
      k.Drop(table);
      continue;
    }
    if (plan.status == TaskPlanStatus::kExhausted) {
      if (ReviewByElimination(*ctx_, t)) continue;
      state_ = QueryState::kNotFound;
      std::string detail = k.map.complete ? "all reachable tables inspected"
                                          : "all reachable tables inspected; no frontier left";
      const auto unreachable = k.Unreachable();
      if (!unreachable.empty()) {
        detail += "; unreachable:";
        for (const auto& n : unreachable) detail += " " + n;
      }
      ctx_->Log(t, EventType::kGaveUp, -1, detail);
      return false;
    }
    if (plan.actions.empty()) {  // the goal holds
      state_ = ctx_->params.deliver ? QueryState::kDelivered : QueryState::kFound;
      return false;
    }
    const ActionKind first = plan.actions.front().kind;
    if (first != ActionKind::kAskOracle && first != ActionKind::kExplore) {
      // Logged when it is not what is left of the plan logged last.
      std::vector<std::string> words;
      for (const auto& a : plan.actions) words.push_back(ToString(a, k.graph));
      const bool rest = words.size() <= plan_text_.size() &&
                        std::equal(words.rbegin(), words.rend(), plan_text_.rbegin());
      if (!rest) {
        std::string text;
        for (const auto& w : words) text += (text.empty() ? "" : " ") + w;
        ctx_->Log(t, EventType::kPlan, table, text);
        plan_text_ = words;
      }
    }
    running_ = Make(plan);
    serving_ = Served(plan);
    const std::string& name = running_name_;
    if (name == "navigate" || name == "grasp" || name == "explore") {
      k.graph.RemoveEdgesFrom(EdgeKind::kAt, k.robot);
    }
    const BehaviourResult r = running_->Start(*ctx_, t);
    if (r.running()) return true;
    if (!Ended(r, t)) return false;
  }
  state_ = QueryState::kNotFound;
  ctx_->Log(t, EventType::kGaveUp, -1, "the planner made no progress");
  return false;
}

bool Executive::Ended(const BehaviourResult& r, double t) {
  Knowledge& k = ctx_->k;
  const std::string name = running_name_;
  running_.reset();
  if (state_ == QueryState::kLearning) {
    if (name == "navigate") {
      if (r.status == BehaviourStatus::kSucceeded) {
        wander_inspect_ = true;
      } else {
        if (!r.logged) ctx_->Log(t, EventType::kUnreachable, wander_table_, r.reason);
        k.Drop(wander_table_);
      }
    }
    return true;
  }
  const int table = k.TableOf(serving_.target);
  if (r.status == BehaviourStatus::kSucceeded) {
    if (name == "navigate") k.graph.SetEdge(EdgeKind::kAt, k.robot, serving_.target, 1.0, t);
    if (serving_.kind == ActionKind::kGrasp) k.grasped_from = serving_.target;
    if (name == "ask_policy" && ctx_->params.rank_only) {
      state_ = QueryState::kRanked;
      return false;
    }
    return true;
  }
  switch (serving_.kind) {
    case ActionKind::kInspectContainer:
    case ActionKind::kVerifyObject:
      // A view out of reach: the table is.
      if (!r.logged) ctx_->Log(t, EventType::kUnreachable, table, r.reason);
      if (table >= 0) k.Drop(table);
      return true;
    case ActionKind::kHandOver:
      Fail(t, "person_unreachable", r.reason);
      return false;
    case ActionKind::kGrasp: {
      const auto colon = r.reason.find(": ");
      if (k.regrasps > 0) {
        // Grasping it again after a slip: it did not fall where a grasp reaches.
        Fail(t, "slipped", k.first_slip + "; grasped again: " + r.reason);
      } else if (colon == std::string::npos) {
        Fail(t, "grasp_failed", r.reason);
      } else {
        Fail(t, r.reason.substr(0, colon), r.reason.substr(colon + 2));
      }
      return false;
    }
    default:
      return true;  // explore: the frontier is blacklisted, or none is left; plan again
  }
}

bool Executive::Slipped(double t) {
  Knowledge& k = ctx_->k;
  const std::string why = k.slipped;
  k.slipped.clear();
  k.held_box.reset();
  k.hold_lost_since_s = -1.0;
  if (k.first_slip.empty()) k.first_slip = why;
  const int table = k.TableOf(k.grasped_from);
  // Where the hand lost it, over the table it was taken from, it fell onto the table; anywhere
  // else onto the floor, out of the arm's reach.
  const bool over_table = table >= 0 && k.RegionOf(table).Contains(k.hold_lost_at_W.head<2>());
  if (k.regrasps >= ctx_->params.max_regrasps || !k.found || !over_table) {
    std::string detail = why;
    if (!over_table) detail += "; it fell where no grasp reaches (no table under the hand)";
    if (k.regrasps > 0) {
      detail +=
          " (after " + std::to_string(k.regrasps) + " re-grasp" + (k.regrasps == 1 ? ")" : "s)");
    }
    Fail(t, "slipped", detail);
    return false;
  }
  // It fell onto the table it was taken from: the grasp looks there again for an object of its
  // size (Grasp::Look) and fails if there is none.
  ++k.regrasps;
  Stop();
  k.graph.SetEdge(EdgeKind::kOn, k.found_node, k.grasped_from, 1.0, t);
  ctx_->Log(t, EventType::kSlipped, table,
            why + "; grasping it again on " + k.map.tables[table].name);
  return true;  // nothing runs: the tick plans anew
}

bool Executive::DecideLearning(double t) {
  Knowledge& k = ctx_->k;
  if (wander_inspect_) {
    wander_inspect_ = false;
    running_ = std::make_unique<Inspect>(wander_table_);
    running_name_ = "inspect";
    if (running_->Start(*ctx_, t).running()) return true;
  }
  const int n = static_cast<int>(k.map.tables.size());
  // Each try either drives or rules a table out, so n tries settle it.
  std::vector<int> candidates;
  for (int i = 0; i < n; ++i) {
    if ((i != wander_table_ || n == 1) && !k.views[i].empty()) candidates.push_back(i);
  }
  while (!candidates.empty()) {
    const int pick = wander_rng_.UniformInt(0, static_cast<int>(candidates.size()) - 1);
    const int table = candidates[pick];
    candidates.erase(candidates.begin() + pick);
    const int view = wander_rng_.UniformInt(0, static_cast<int>(k.views[table].size()) - 1);
    running_ = std::make_unique<Navigate>(
        Navigate::Goal{k.views[table][view], Navigate::Purpose::kWander, table});
    running_name_ = "navigate";
    if (running_->Start(*ctx_, t).running()) {
      wander_table_ = table;
      return true;
    }
  }
  // Nowhere to go: the phase ends here.
  running_.reset();
  ctx_->follower.Stop();
  learn_until_s_ = t;
  ctx_->learning = false;
  ctx_->Log(t, EventType::kPassiveDone, -1, "no table reachable");
  state_ = QueryState::kIdle;
  return false;
}

bool Executive::Revise(double t) {
  revision_ = ctx_->k.revision;
  const TaskPlan plan = Plan();
  if (plan.status == TaskPlanStatus::kPlanned && !plan.actions.empty() &&
      Served(plan) == serving_) {
    return false;  // the running behaviour still serves the plan
  }
  running_->Abandon(*ctx_);
  running_.reset();
  Decide(t);
  return true;
}

Command Executive::Tick(const Observation& obs, double dt) {
  const double t = obs.stamp_s;
  const bool searching = state_ == QueryState::kSearching;
  Command cmd = ctx_->Hold();
  std::string name;
  try {
    if (searching && !ctx_->k.slipped.empty() && !Slipped(t)) return ctx_->Hold();
    if (!running_) {
      if (!Decide(t)) return ctx_->Hold();
    } else if (searching && ctx_->k.revision != revision_) {
      Revise(t);
      if (!running_) return ctx_->Hold();
    }
    name = running_->name();
    const BehaviourResult r = running_->Tick(*ctx_, obs, dt, &cmd);
    if (!r.running()) {
      if (Ended(r, t)) Decide(t);
      return cmd;
    }
    if (searching && ctx_->k.revision != revision_ && Revise(t)) return ctx_->Hold();
    return cmd;
  } catch (const std::exception& e) {
    if (name.empty() && running_) name = running_->name();
    Fail(t, "behaviour_error", (name.empty() ? "executive" : name) + ": " + e.what());
    return ctx_->Hold();
  }
}

}  // namespace seekbench::planning
