#include "planning/task_planner.h"

#include <deque>
#include <map>
#include <stdexcept>
#include <tuple>

namespace seekbench::planning {
namespace {

// Progress of the delivery, in the order the actions make it.
enum class Stage { kBelieved, kSeen, kVerified, kHeld, kDelivered };

struct State {
  NodeId room, at;
  Stage stage;
  auto operator<=>(const State&) const = default;
};

}  // namespace

const char* ActionKindName(ActionKind kind) {
  switch (kind) {
    case ActionKind::kAskOracle:
      return "ask_oracle";
    case ActionKind::kGoToRoom:
      return "go_to_room";
    case ActionKind::kGoToContainer:
      return "go_to_container";
    case ActionKind::kInspectContainer:
      return "inspect_container";
    case ActionKind::kVerifyObject:
      return "verify_object";
    case ActionKind::kGrasp:
      return "grasp";
    case ActionKind::kGoToPerson:
      return "go_to_person";
    case ActionKind::kHandOver:
      return "hand_over";
    case ActionKind::kExplore:
      return "explore";
  }
  return "?";
}

std::string ToString(const TaskAction& a, const WorldModel& wm) {
  return std::string(ActionKindName(a.kind)) + "(" +
         (a.target.valid() ? wm.node(a.target).name : std::string()) + ")";
}

ObjectBelief BeliefAbout(const WorldModel& wm, const std::string& label, NodeId* container) {
  *container = NodeId{};
  for (NodeId person : wm.Nodes(NodeKind::kPerson)) {
    for (NodeId o : wm.Targets(EdgeKind::kHolds, person)) {
      if (wm.node(o).label == label) return ObjectBelief::kDelivered;
    }
  }
  for (NodeId robot : wm.Nodes(NodeKind::kRobot)) {
    for (NodeId o : wm.Targets(EdgeKind::kHolds, robot)) {
      if (wm.node(o).label == label) return ObjectBelief::kHeld;
    }
  }
  for (bool verified : {true, false}) {
    for (NodeId o : wm.Nodes(NodeKind::kObject)) {
      if (wm.node(o).label != label || (verified && !wm.node(o).verified)) continue;
      for (NodeId c : wm.Targets(EdgeKind::kOn, o)) {
        if (wm.node(c).unreachable) continue;
        *container = c;
        return verified ? ObjectBelief::kVerified : ObjectBelief::kSeen;
      }
    }
  }
  for (NodeId o : wm.Nodes(NodeKind::kObject)) {
    if (wm.node(o).label != label) continue;
    for (NodeId c : wm.Targets(EdgeKind::kBelievedAt, o)) {
      if (wm.node(c).searched || wm.node(c).unreachable) continue;
      *container = c;
      return ObjectBelief::kBelieved;
    }
  }
  return ObjectBelief::kUnknown;
}

TaskPlan PlanDelivery(const WorldModel& wm, const DeliveryGoal& goal) {
  const auto robots = wm.Nodes(NodeKind::kRobot);
  if (robots.empty() || !wm.RoomOf(robots.front())) {
    throw std::invalid_argument("PlanDelivery: the world model has no robot in a room");
  }
  if (!goal.person.valid() || wm.node(goal.person).kind != NodeKind::kPerson ||
      !wm.RoomOf(goal.person)) {
    throw std::invalid_argument("PlanDelivery: the goal's person is not a person in a room");
  }
  const NodeId robot = robots.front();
  const NodeId person_room = *wm.RoomOf(goal.person);
  TaskPlan plan;
  NodeId container;
  const ObjectBelief belief = BeliefAbout(wm, goal.object_label, &container);
  if (belief == ObjectBelief::kDelivered || (!goal.deliver && belief == ObjectBelief::kVerified)) {
    plan.status = TaskPlanStatus::kPlanned;  // nothing left to do
    return plan;
  }
  if (belief == ObjectBelief::kUnknown) {
    bool candidate = false;
    for (NodeId c : wm.Nodes(NodeKind::kContainer)) {
      candidate = candidate || (!wm.node(c).searched && !wm.node(c).unreachable);
    }
    if (candidate || goal.can_explore) {
      plan.status = TaskPlanStatus::kPlanned;
      plan.actions.push_back({candidate ? ActionKind::kAskOracle : ActionKind::kExplore, NodeId{}});
    } else {
      plan.status = TaskPlanStatus::kExhausted;
      plan.reason = "no container left to search";
    }
    return plan;
  }
  const NodeId container_room =
      container.valid() ? wm.RoomOf(container).value_or(NodeId{}) : NodeId{};
  if (container.valid() && !container_room.valid()) {
    plan.reason = "container " + wm.node(container).name + " is in no room";
    return plan;
  }
  // The plan starts in the robot's room, at the container or person it stands at if any.
  const auto at = wm.Targets(EdgeKind::kAt, robot);
  State start{*wm.RoomOf(robot), at.empty() ? NodeId{} : at.front(),
              belief == ObjectBelief::kHeld       ? Stage::kHeld
              : belief == ObjectBelief::kVerified ? Stage::kVerified
              : belief == ObjectBelief::kSeen     ? Stage::kSeen
                                                  : Stage::kBelieved};
  const Stage done = goal.deliver ? Stage::kDelivered : Stage::kVerified;
  std::map<State, std::pair<State, TaskAction>> parent;
  std::deque<State> open{start};
  parent.emplace(start, std::make_pair(start, TaskAction{ActionKind::kAskOracle, NodeId{}}));
  while (!open.empty()) {
    const State s = open.front();
    open.pop_front();
    ++plan.expanded;
    if (s.stage == done) {
      for (State x = s; !(x == start);) {
        const auto& [prev, action] = parent.at(x);
        plan.actions.insert(plan.actions.begin(), action);
        x = prev;
      }
      plan.status = TaskPlanStatus::kPlanned;
      return plan;
    }
    std::vector<std::pair<TaskAction, State>> next;
    for (NodeId r : wm.AdjacentRooms(s.room)) {
      next.push_back({{ActionKind::kGoToRoom, r}, State{r, NodeId{}, s.stage}});
    }
    const bool at_container = s.at.valid() && s.at == container;
    if (s.stage < Stage::kHeld && s.room == container_room && !at_container) {
      next.push_back({{ActionKind::kGoToContainer, container}, State{s.room, container, s.stage}});
    }
    if (at_container && s.stage == Stage::kBelieved) {
      next.push_back(
          {{ActionKind::kInspectContainer, container}, State{s.room, s.at, Stage::kSeen}});
    }
    if (at_container && s.stage == Stage::kSeen) {
      next.push_back(
          {{ActionKind::kVerifyObject, container}, State{s.room, s.at, Stage::kVerified}});
    }
    if (at_container && s.stage == Stage::kVerified) {
      next.push_back({{ActionKind::kGrasp, container}, State{s.room, s.at, Stage::kHeld}});
    }
    if (s.stage == Stage::kHeld && s.room == person_room && s.at != goal.person) {
      next.push_back({{ActionKind::kGoToPerson, goal.person}, State{s.room, goal.person, s.stage}});
    }
    if (s.stage == Stage::kHeld && s.at == goal.person) {
      next.push_back(
          {{ActionKind::kHandOver, goal.person}, State{s.room, s.at, Stage::kDelivered}});
    }
    for (const auto& [action, n] : next) {
      if (parent.emplace(n, std::make_pair(s, action)).second) open.push_back(n);
    }
  }
  plan.reason = "no route through the rooms' doors reaches " +
                (container.valid() && start.stage < Stage::kHeld ? wm.node(container).name
                                                                 : wm.node(goal.person).name);
  return plan;
}

}  // namespace seekbench::planning
