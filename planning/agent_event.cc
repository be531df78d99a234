#include "planning/agent_event.h"

namespace seekbench::planning {

const char* EventTypeName(EventType type) {
  switch (type) {
    case EventType::kQuery:
      return "query";
    case EventType::kSemantics:
      return "semantics";
    case EventType::kPlan:
      return "plan";
    case EventType::kAskOracle:
      return "ask_oracle";
    case EventType::kFallback:
      return "fallback";
    case EventType::kGaveUp:
      return "gave_up";
    case EventType::kFailed:
      return "failed";
    case EventType::kChoose:
      return "choose";
    case EventType::kSecondView:
      return "second_view";
    case EventType::kWander:
      return "wander";
    case EventType::kReplan:
      return "replan";
    case EventType::kRecovery:
      return "recovery";
    case EventType::kUnreachable:
      return "unreachable";
    case EventType::kDoorBlocked:
      return "door_blocked";
    case EventType::kDoorOpen:
      return "door_open";
    case EventType::kArrived:
      return "arrived";
    case EventType::kInspected:
      return "inspected";
    case EventType::kVerify:
      return "verify";
    case EventType::kGlimpse:
      return "glimpse";
    case EventType::kDivert:
      return "divert";
    case EventType::kFound:
      return "found";
    case EventType::kMiss:
      return "miss";
    case EventType::kExplore:
      return "explore";
    case EventType::kTableFound:
      return "table_found";
    case EventType::kTableGrown:
      return "table_grown";
    case EventType::kFrontierDone:
      return "frontier_done";
    case EventType::kGraspPlan:
      return "grasp_plan";
    case EventType::kGraspApproach:
      return "grasp_approach";
    case EventType::kGraspLook:
      return "grasp_look";
    case EventType::kMagicGrasp:
      return "magic_grasp";
    case EventType::kArmPlan:
      return "arm_plan";
    case EventType::kGrasped:
      return "grasped";
    case EventType::kGraspFailed:
      return "grasp_failed";
    case EventType::kGraspEmpty:
      return "grasp_empty";
    case EventType::kSlipped:
      return "slipped";
    case EventType::kGoToPerson:
      return "go_to_person";
    case EventType::kHandOver:
      return "hand_over";
    case EventType::kPassiveLearning:
      return "passive_learning";
    case EventType::kPassiveDone:
      return "passive_done";
  }
  return "?";
}

const std::vector<EventType>& AllEventTypes() {
  static const std::vector<EventType> all{EventType::kQuery,
                                          EventType::kSemantics,
                                          EventType::kPlan,
                                          EventType::kAskOracle,
                                          EventType::kFallback,
                                          EventType::kGaveUp,
                                          EventType::kFailed,
                                          EventType::kChoose,
                                          EventType::kSecondView,
                                          EventType::kWander,
                                          EventType::kReplan,
                                          EventType::kRecovery,
                                          EventType::kUnreachable,
                                          EventType::kDoorBlocked,
                                          EventType::kDoorOpen,
                                          EventType::kArrived,
                                          EventType::kInspected,
                                          EventType::kVerify,
                                          EventType::kGlimpse,
                                          EventType::kDivert,
                                          EventType::kFound,
                                          EventType::kMiss,
                                          EventType::kExplore,
                                          EventType::kTableFound,
                                          EventType::kTableGrown,
                                          EventType::kFrontierDone,
                                          EventType::kGraspPlan,
                                          EventType::kGraspApproach,
                                          EventType::kGraspLook,
                                          EventType::kMagicGrasp,
                                          EventType::kArmPlan,
                                          EventType::kGrasped,
                                          EventType::kGraspFailed,
                                          EventType::kGraspEmpty,
                                          EventType::kSlipped,
                                          EventType::kGoToPerson,
                                          EventType::kHandOver,
                                          EventType::kPassiveLearning,
                                          EventType::kPassiveDone};
  return all;
}

std::optional<EventType> ParseEventType(std::string_view name) {
  for (EventType t : AllEventTypes()) {
    if (name == EventTypeName(t)) return t;
  }
  return std::nullopt;
}

std::string VerdictOf(const AgentEvent& e) {
  if (e.type == EventType::kFound) return "found";
  if (e.type != EventType::kMiss) return "";
  for (const char* verdict : {"absent", "undecided"}) {
    const std::string word = std::string(verdict) + ":";
    if (e.detail.compare(0, word.size(), word) == 0) return verdict;
  }
  return "";
}

}  // namespace seekbench::planning
