#pragma once
/// The executive (thesis ch. 1: agents that share one world model, an executive that hands them
/// the plan's actions): it plans the request from the world model (task_planner.h), runs the
/// plan's first action through the behaviour the table in executive.cc names for its kind, and
/// plans again whenever that behaviour ends or an updater changes what the plan depends on (a
/// sighting in passing, a door, a table found). It ends the query when the goal holds (found,
/// delivered), nothing is left to search, or an action fails the delivery.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/rng.h"
#include "perception/word_vectors.h"
#include "planning/behaviours.h"
#include "planning/search_policy.h"
#include "planning/task_planner.h"

namespace seekbench::planning {

/// kSearching lasts until the query ends: found (find task), delivered (deliver task), not
/// found, or failed (a delivery that could not be completed, or a behaviour that threw:
/// failure_reason() says why). kLearning: the passive learning phase, then kIdle. kRanked: a
/// rank-only query (AgentParams::rank_only) ended with its first choice.
enum class QueryState {
  kIdle,
  kSearching,
  kFound,
  kDelivered,
  kNotFound,
  kFailed,
  kLearning,
  kRanked
};

/// What a behaviour is made from: the plan whose first action it runs and what it may use.
struct BehaviourArgs {
  AgentContext& ctx;
  const TaskPlan& plan;
  SearchPolicy* policy;
  Rng* rng;
  const perception::WordVectors* words;
};

/// One row of the executive's table: the behaviour that runs an action kind.
struct BehaviourRow {
  ActionKind action;
  const char* behaviour;
  const char* how;  // what it does with the action
  std::function<std::unique_ptr<Behaviour>(const BehaviourArgs& args)> make;
};
/// The plan's first action that is not a navigation (go_to_room, go_to_container,
/// go_to_person): what a drive at the plan's head leads to.
/// @pre plan.actions is not empty.
const TaskAction& ActingAction(const TaskPlan& plan);
/// The table, one row per action kind.
const std::vector<BehaviourRow>& BehaviourTable();

class Executive {
 public:
  /// `ctx`, `policy` and `rng` outlive the executive. `table`: the behaviours to run each action
  /// kind with (tests give fakes).
  Executive(AgentContext* ctx, SearchPolicy* policy, Rng* rng,
            std::vector<BehaviourRow> table = BehaviourTable());
  void SetWordVectors(const perception::WordVectors* words) { words_ = words; }
  /// The policy the next ask_policy behaviour asks (`policy` outlives the executive).
  void SetPolicy(SearchPolicy* policy) { policy_ = policy; }
  /// A new query for the request already resolved into the knowledge.
  void StartQuery();
  /// The PLSA's passive phase: wander from table to table (chosen at random with `wander_rng`)
  /// until `until_s`, inspecting each.
  void StartPassiveLearning(double until_s, Rng wander_rng);
  /// Ends the passive phase once its time is up (logged with what it learned).
  void EndLearningIfDue(double t);
  /// One tick after the updaters: the command to send. A behaviour that throws fails the query
  /// with `behaviour_error: <behaviour>: <message>`.
  Command Tick(const Observation& obs, double dt);

  QueryState state() const { return state_; }
  const std::string& failure_reason() const { return failure_; }
  /// The behaviour running now ("" if none).
  const char* running() const { return running_ ? running_->name() : ""; }

 private:
  /// What a behaviour serves: the action of the plan it acts on (a navigation serves the first
  /// action after it that is not one).
  struct Serving {
    ActionKind kind{ActionKind::kAskOracle};
    NodeId target;
    bool operator==(const Serving&) const = default;
  };
  /// Plans and starts behaviours until one runs (true) or the query ends.
  bool Decide(double t);
  /// Plans again after the knowledge changed; true if the running behaviour was replaced.
  bool Revise(double t);
  TaskPlan Plan() const;
  static Serving Served(const TaskPlan& plan);
  /// The behaviour the table names for the plan's first action (its row's name kept).
  std::unique_ptr<Behaviour> Make(const TaskPlan& plan);
  /// After a behaviour ended: updates the world model for what it did; false if the query ended.
  bool Ended(const BehaviourResult& r, double t);
  bool DecideLearning(double t);
  /// The held object left the hand: the plan goes back to grasping it on the container it was
  /// taken from, while re-grasps are left (true); else the query ends `slipped`.
  bool Slipped(double t);
  void Fail(double t, const std::string& code, const std::string& detail);
  void Stop();

  AgentContext* ctx_;
  std::vector<BehaviourRow> table_;
  SearchPolicy* policy_;
  Rng* rng_;
  const perception::WordVectors* words_{nullptr};
  QueryState state_{QueryState::kIdle};
  std::string failure_;
  std::unique_ptr<Behaviour> running_;
  std::string running_name_;  // its row's behaviour name
  Serving serving_;
  std::vector<std::string> plan_text_;  // the plan last logged, an action per word
  int revision_{0};                     // the knowledge's revision the plan was made at
  // The passive phase.
  double learn_until_s_{0};
  Rng wander_rng_{0};
  int wander_table_{-1};
  bool wander_inspect_{false};  // arrived: inspect wander_table_ next
};

}  // namespace seekbench::planning
