#pragma once
/// What the agent decided and what came of it, for the judge, the report, the timeline and the
/// replay log: a typed event with a payload (a table, a text, a position). The text forms
/// ("arrived", "found", ...) are those the timeline and the replay log keep.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace seekbench::planning {

enum class EventType {
  // The query and its plan.
  kQuery,      // the request and the label it was resolved to
  kSemantics,  // the PLSA's similarity of the request to each table
  kPlan,       // the task planner's plan, when it changed
  kAskOracle,  // the search policy chose a table (its name in the detail)
  kFallback,   // an informed policy could not rank and asked its fallback (why)
  kGaveUp,     // the query ended not found (why)
  kFailed,     // a delivery could not be completed (code: detail)
  // Navigation.
  kChoose,       // driving to a table's first view
  kSecondView,   // driving to another view of the same table
  kWander,       // passive learning: driving to a table chosen at random
  kReplan,       // a new path to the same goal (why)
  kRecovery,     // stuck: backing off
  kUnreachable,  // a table, frontier or goal given up as out of reach (why)
  kDoorBlocked,
  kDoorOpen,
  // Search.
  kArrived,    // at a table's first view (once per visit; the visit ends with found or miss)
  kInspected,  // what the camera recognized on the table
  kVerify,     // the object is likely here, or something was not recognized: looking again
  kGlimpse,    // a table seen in passing and what it showed
  kDivert,     // the object was seen in passing: its table is searched next
  kFound,      // the object's estimated position is the payload
  kMiss,
  // Exploration.
  kExplore,  // driving to a frontier
  kTableFound,
  kTableGrown,
  kFrontierDone,
  // Delivery.
  kGraspPlan,
  kGraspApproach,
  kGraspLook,
  kMagicGrasp,  // the `grasp` privilege's attach
  kArmPlan,     // a collision-free arm path, or why there is none
  kGrasped,
  kGraspFailed,  // a grasp pose or an arm path given up before the fingers closed (why)
  kGraspEmpty,   // the fingers closed, lifted and met: the arm's grasp held nothing
  kSlipped,      // the held object left the hand on the way (why); sought again where it was
  kGoToPerson,
  kHandOver,
  // The PLSA's passive phase.
  kPassiveLearning,
  kPassiveDone,
};

/// "query", "ask_oracle", "arrived", ... (the timeline's and the replay log's words).
const char* EventTypeName(EventType type);
/// The type a name denotes, or nullopt.
std::optional<EventType> ParseEventType(std::string_view name);
/// Every type, in declaration order.
const std::vector<EventType>& AllEventTypes();

struct AgentEvent {
  double stamp_s{0};
  EventType type{EventType::kQuery};
  int table{-1};  // the agent's table index, or -1
  std::string detail;
  Eigen::Vector3d position_W{0, 0, 0};  // found: the object's estimated position
};

/// A visit's verdict (perception/verification.h) as its found or miss event says it: "found",
/// or the miss's "absent" or "undecided"; "" for any other event or a miss without a verdict
/// (no frame of the table).
std::string VerdictOf(const AgentEvent& e);

}  // namespace seekbench::planning
