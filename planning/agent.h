#pragma once
/// The robot's brain, as wiring: the updaters (updaters.h) turn each observation into knowledge
/// (knowledge.h), then the executive (executive.h) plans the request from the world model and
/// runs the plan's first action through a behaviour (behaviours.h): ask the search policy which
/// table next, drive there, inspect it, verify, grasp, go to the person, hand over, or explore
/// where the map lacks the tables. It sees only Observations (DESIGN.md, agent boundary).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "perception/recognizer.h"
#include "perception/semantic_memory.h"
#include "perception/word_vectors.h"
#include "planning/agent_event.h"
#include "planning/agent_params.h"
#include "planning/behaviour.h"
#include "planning/executive.h"
#include "planning/knowledge.h"
#include "planning/path_follower.h"
#include "planning/prior_map.h"
#include "planning/search_policy.h"
#include "planning/updaters.h"
#include "planning/world_model.h"
#include "robots/shelly.h"

namespace seekbench::planning {

class Agent {
 public:
  /// A table of `map` with no free approach pose is out of reach for good (Knowledge).
  Agent(PriorMap map, robots::ShellyParams robot, perception::Recognizer recognizer,
        std::unique_ptr<SearchPolicy> policy, AgentParams params, Rng rng);
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  /// The robot was placed and its odometry restarted at its true pose (the experimenter told
  /// it where it is): forget the scan-matching correction.
  void ResetLocalization() { localizer_.Reset(); }
  /// Swaps modules for ground truth (the scenario's `privileges`, for ablations).
  /// @throws std::invalid_argument if `which` is not empty and `privileged` is null.
  void GrantPrivileges(Privileged* privileged, PrivilegeSet which);
  /// Another search policy takes over, between queries (nothing before the first query asks
  /// the policy: episodes of several policies share their passive phase).
  /// @pre state() is not kSearching.
  void SetSearchPolicy(std::unique_ptr<SearchPolicy> policy);
  /// The semantic model (word vectors) of the PLSA and of query understanding; without one,
  /// requests must name a label and only direct matching ranks tables.
  void SetWordVectors(std::shared_ptr<const perception::WordVectors> words);
  /// The PLSA's passive learning (thesis ch. 4 sec. 4): for `seconds` the robot wanders from
  /// table to table (a random one each time), and every picture of a table it takes teaches the
  /// semantic memory; state() is kLearning until then.
  void StartPassiveLearning(double seconds, double stamp_s);
  /// Begins the search for `request`, plain English ("bring me the plush", "a toy that is not
  /// a ball") or a label. The request is parsed (request.h); the object sought is the label it
  /// names, or else the label most similar to it. Tables are searched afresh.
  /// A delivery goes to `caller` where given (they say where they hold out their hands), else
  /// to where the robot stands now.
  void StartQuery(const std::string& request, double stamp_s,
                  const std::optional<Caller>& caller = std::nullopt);
  /// The label the current request was resolved to.
  const std::string& sought_label() const { return k_.request.label; }
  /// The PLSA's semantic similarity of the current request to each table when it was asked
  /// (nullopt: no picture of the table, or no known word).
  const std::vector<std::optional<double>>& request_similarity() const { return request_ss_; }
  const perception::SemanticMemory& semantic_memory() const { return k_.memory; }
  /// Every picture that taught the semantic memory, with its table, in order (the buffer
  /// keeps only the last ones).
  const std::vector<std::pair<int, perception::LabelledImage>>& learned_images() const {
    return k_.learned;
  }
  /// One control tick.
  Command Step(const Observation& obs);

  QueryState state() const { return executive_.state(); }
  /// kFailed: a short code (ungraspable, no_grasp, grasp_failed, slipped, person_unreachable,
  /// behaviour_error), a colon and the detail.
  const std::string& failure_reason() const { return executive_.failure_reason(); }
  /// True while the gripper holds what the robot grasped (it believes).
  bool holding() const { return k_.Holding(); }
  const std::vector<AgentEvent>& events() const { return events_; }
  const SearchPolicy& policy() const { return *policy_; }
  /// The behaviour running now ("" if none).
  const char* behaviour() const { return executive_.running(); }
  /// The approach pose of table i (facing its centre).
  const Pose2& ApproachPose(int table) const { return k_.ApproachPose(table); }
  /// False for a table of the prior map with no free approach pose (out of reach for good).
  bool HasApproachPose(int table) const { return !k_.views.at(table).empty(); }
  /// All views of table i: the approach pose first, then the other free side, if any.
  const std::vector<Pose2>& Views(int table) const { return k_.views.at(table); }
  /// What the agent knows now: the prior map's rooms, doors and tables, where it believes it
  /// is, what it has recognized on which table, which tables it searched for the current
  /// query and where its policy believes the sought object is.
  const WorldModel& world() const { return k_.graph; }
  /// The agent's map: the prior map and, where it explores, the tables it found (in the
  /// order found; event table indices refer to these).
  const PriorMap& map() const { return k_.map; }
  /// Where the agent believes its base is: odometry corrected by scan matching.
  const Pose2& pose_estimate() const { return k_.estimate; }

 private:
  robots::ShellyParams robot_;
  perception::Recognizer recognizer_;
  std::unique_ptr<SearchPolicy> policy_;
  AgentParams p_;
  Rng rng_;
  Knowledge k_;
  std::vector<AgentEvent> events_;
  PathFollower follower_;
  AgentContext ctx_;
  Localizer localizer_;
  Executive executive_;
  std::shared_ptr<const perception::WordVectors> words_;
  std::vector<std::optional<double>> request_ss_;
  bool place_person_{false};  // whoever asked stands where the robot is on the next tick
  double last_stamp_s_{0};
};

}  // namespace seekbench::planning
