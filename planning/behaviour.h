#pragma once
/// A behaviour runs one action of the task plan (executive.h): it starts, ticks on observations
/// and ends Succeeded or Failed with a reason. What it finds it records in the agent's knowledge
/// (knowledge.h); how it moves the robot it says in the command of each tick. A behaviour may be
/// abandoned at any tick when the executive replans; it holds no state the next one needs.

#include <memory>
#include <string>
#include <vector>

#include "core/types.h"
#include "perception/inspect.h"
#include "perception/recognizer.h"
#include "planning/agent_event.h"
#include "planning/agent_params.h"
#include "planning/knowledge.h"
#include "planning/path_follower.h"
#include "planning/privileged.h"
#include "robots/shelly.h"

namespace seekbench::planning {

enum class BehaviourStatus { kRunning, kSucceeded, kFailed };
const char* BehaviourStatusName(BehaviourStatus s);

struct BehaviourResult {
  BehaviourStatus status{BehaviourStatus::kRunning};
  /// Failed: why, as "code: detail" where the query fails with it (ungraspable, no_grasp,
  /// grasp_failed, person_unreachable), else plain text. Succeeded: an outcome word (e.g. "found",
  /// "miss").
  std::string reason;
  bool logged{false};  // the behaviour logged the failure itself

  static BehaviourResult Running() { return {}; }
  static BehaviourResult Succeeded(std::string outcome = "") {
    return {BehaviourStatus::kSucceeded, std::move(outcome), false};
  }
  static BehaviourResult Failed(std::string why, bool logged = false) {
    return {BehaviourStatus::kFailed, std::move(why), logged};
  }
  bool running() const { return status == BehaviourStatus::kRunning; }
};

/// What behaviours share: the agent's fixed parts, its knowledge and its event log.
struct AgentContext {
  const AgentParams& params;
  const robots::ShellyParams& robot;
  const perception::Recognizer& recognizer;
  Knowledge& k;
  std::vector<AgentEvent>& events;
  /// The base's path follower, one for every drive (its velocity carries over between them).
  PathFollower& follower;
  Eigen::Isometry3d X_BL;  // the base laser in the base frame
  bool learning{false};    // the PLSA's passive phase
  /// Ground truth the scenario's `privileges` swap in for modules (null and empty: none).
  Privileged* privileged{nullptr};
  PrivilegeSet privileges{};

  void Log(double t, EventType type, int table, const std::string& detail = "",
           const Eigen::Vector3d& p = Eigen::Vector3d::Zero()) const {
    events.push_back(AgentEvent{t, type, table, detail, p});
  }
  /// The head where it was last aimed and the arm folded, or holding what it grasped; no base
  /// motion.
  Command Hold() const;
  /// Sets the arm and gripper for driving or waiting: folded and open, or holding the object.
  void SetArm(Command* cmd) const;
  /// What the frame shows on `table`: the perception module's segmentation and recognition
  /// (perception/inspect.h) or, with the `perception` privilege, the true objects in view.
  /// @param X_WC the camera's optical frame as the robot estimates it.
  perception::Inspection See(const RgbdFrame& frame, const Eigen::Isometry3d& X_WC,
                             const perception::TableRegion& table,
                             const perception::InspectParams& params) const;
  /// `cmd` without motion toward laser returns within safety_distance_m of the footprint, the
  /// map within map_guard_distance_m and seen obstacles within seen_guard_distance_m.
  Command Guard(Command cmd) const;
};

class Behaviour {
 public:
  virtual ~Behaviour() = default;
  /// The behaviour's name, as the executive's table has it.
  virtual const char* name() const = 0;
  /// Starts at `t` from the estimated pose. May end at once: an action done in no time (asking
  /// the policy) or one that cannot start (no path).
  virtual BehaviourResult Start(AgentContext& ctx, double t) = 0;
  /// One control tick, `dt` after the last; writes the command to send into *cmd.
  virtual BehaviourResult Tick(AgentContext& ctx, const Observation& obs, double dt,
                               Command* cmd) = 0;
  /// Abandoned before it ended (the executive replans): stops what it started.
  virtual void Abandon(AgentContext& ctx) {}
};

}  // namespace seekbench::planning
