#pragma once
/// The task planner: forward breadth-first search over symbolic states read from the world
/// model, from "the robot is somewhere, the requested object may be anywhere" to "the person
/// holds it". Action schemas (preconditions, effects) are those of the delivery task (thesis
/// ch. 9, ch. 3 §IV). Where the object is unknown the plan is the information-gathering action
/// `ask_oracle` alone: the executive asks a SearchPolicy, writes the answer into the world model
/// as a `believed_at` edge, and plans again; it replans likewise after every failed action.

#include <string>
#include <vector>

#include "planning/world_model.h"

namespace seekbench::planning {

enum class ActionKind {
  kAskOracle,
  kGoToRoom,
  kGoToContainer,
  kInspectContainer,
  kVerifyObject,
  kGrasp,
  kGoToPerson,
  kHandOver,
  kExplore,
};
const char* ActionKindName(ActionKind kind);

struct TaskAction {
  ActionKind kind;
  NodeId target;  // the room, container or person acted on (none for ask_oracle)
};

struct DeliveryGoal {
  std::string object_label;  // what was asked for
  NodeId person;             // who gets it (a kPerson node `in` a room)
  /// False: the goal is only to find the object (a verified sighting); no grasp, no hand-over.
  bool deliver{true};
  /// Where no container is left to search, whether exploring may find more.
  bool can_explore{false};
};

/// kPlanned with no actions: the goal holds already. kExhausted: the object is unknown and no
/// container is left to search or explore for.
enum class TaskPlanStatus { kPlanned, kUnreachable, kExhausted };

struct TaskPlan {
  TaskPlanStatus status{TaskPlanStatus::kUnreachable};
  std::vector<TaskAction> actions;
  std::string reason;  // why, when unreachable
  int expanded{0};     // states expanded
};

/// Where the sought object stands in the world model, as the planner sees it.
enum class ObjectBelief { kUnknown, kBelieved, kSeen, kVerified, kHeld, kDelivered };

/// The belief about `label` and the container it concerns (none when unknown, held or
/// delivered): delivered if a person `holds` an object with the label; held if the robot does;
/// verified if one that perception accepted is `on` a container; seen if any is; believed if a
/// node with the label is `believed_at` a container not yet searched. Containers out of reach
/// count for none.
ObjectBelief BeliefAbout(const WorldModel& wm, const std::string& label, NodeId* container);

/// The robot starts where it is `at`, if anywhere. Containers are candidates for the search
/// while neither searched nor unreachable.
/// @throws std::invalid_argument if the model has no robot `in` a room or `goal.person` is not
/// a person `in` a room.
TaskPlan PlanDelivery(const WorldModel& wm, const DeliveryGoal& goal);

/// "go_to_room(kitchen_1)", ...
std::string ToString(const TaskAction& a, const WorldModel& wm);

}  // namespace seekbench::planning
