#pragma once
/// One episode: a scene from the seed, the robot, the agent with one policy, and a sequence
/// of queries run in closed loop on simulated sensors. The trace it returns is what the
/// judge scores and the pictures draw.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mjcf_model.h"
#include "core/types.h"
#include "eval/episode/stages.h"
#include "perception/inspect.h"
#include "perception/recognizer.h"
#include "perception/semantic_memory.h"
#include "perception/word_vectors.h"
#include "planning/agent.h"
#include "planning/world_model.h"
#include "scenarios/scenario.h"
#include "scenes/scene_spec.h"

namespace seekbench::sim {
struct DepthNoiseParams;
}

namespace seekbench::sim {
class World;
}

namespace seekbench::eval {

struct TrajectorySample {
  double stamp_s;
  int query;  // index of the query being searched
  Pose2 truth;
  Pose2 odometry;
  Pose2 estimate;  // the agent's: odometry corrected by scan matching
  /// |estimate - truth| at the observation the estimate was made from (the samples' poses are
  /// a control tick apart: estimate before, truth after the tick's motion).
  double localization_error_m{0};
};

/// An object's true bounding box in the world (centre, orientation, full extents).
struct TrueBox {
  Eigen::Vector3d center_W{0, 0, 0};
  Eigen::Quaterniond orientation_W{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d size_m{0, 0, 0};
};

struct QueryRecord {
  int index{0};
  std::string category;      // the target's label
  std::string request;       // the words asked (queries.wording): "cereal box", "cornflakes"
  std::string sought_label;  // what the robot resolved the request to
  /// The PLSA's semantic similarity of the request to each scene table when it was asked
  /// (nullopt: no picture of it, or no known word); empty with a map the robot explores.
  std::vector<std::optional<double>> semantic_scores;
  std::string fallback;  // the first policy fallback of the query and why, or ""
  std::string target_object;
  int target_index{-1};  // into SceneSpec::objects (MuJoCo body obj_<index>)
  int target_table{-1};
  double start_s{0}, end_s{0};
  Pose2 start_pose;   // true base pose when the query was asked
  int person{-1};     // who asked for a delivery (SceneSpec::people), -1 for none
  Pose2 person_pose;  // where they were
  int collisions{0};  // contacts begun between the robot and anything but the floor
  /// Each collision's sim time and what the robot touched (for the timeline).
  std::vector<std::pair<double, std::string>> collision_log;
  std::size_t first_event{0}, end_event{0};  // agent events [first, end) of this query
  /// found | delivered | not_found | timeout | sim_diverged | ungraspable | no_grasp | grasp_failed
  /// | slipped | person_unreachable | nothing_delivered | wrong_object_delivered | ranked (task
  /// rank)
  std::string outcome;
  std::string failure_detail;                  // the agent's reason, for outcomes it failed
  Eigen::Vector3d target_position_W{0, 0, 0};  // true position when the agent answered
  /// Every object's true bounding box when the agent answered (index as SceneSpec::objects),
  /// for the judge's nearest-object test.
  std::vector<TrueBox> objects_W;
  std::vector<TrueBox> objects_start_W;  // and when it was asked (the judge's found stage)
  /// The fetch's stages as the judge saw them (found_s is the judge's, from the events).
  FetchStages stages;
  /// What the judge saw of the target's pick and of the arm's contacts: sim time and text.
  std::vector<std::pair<double, std::string>> stage_log;
  /// Objects near the robot left without a physics carrier: the most at once, and the sim
  /// time during the query that any was left (0 in a sound run).
  int uncarried_objects{0};
  double uncarried_s{0.0};
};

/// Where an episode's wall time went (s).
struct EpisodeTimings {
  double stability_check_s{0};  // the 1 s all-free-bodies check of the home
  double physics_s{0};          // World::Step, with resting objects' carriers
  double laser_s{0};            // base and tilting laser ray casts
  double render_s{0};           // head camera RGB-D frames (off-screen GL)
  double agent_s{0};            // Agent::Step: perception, localization, planning
};

struct EpisodeTrace {
  scenes::SceneSpec spec;
  std::vector<Pose2> approach_poses;  // the agent's, per table (for pictures)
  std::vector<TrajectorySample> trajectory;
  std::vector<planning::AgentEvent> events;
  planning::WorldModel world_model;  // the agent's, at the end (planning/world_model.h)
  /// The most objects near the robot at once that had no carrier (sim/resting_objects.h):
  /// they did not collide. 0 in a sound run; the timeline says so otherwise.
  int max_uncarried_objects{0};
  std::vector<QueryRecord> queries;
  /// The passive learning phase (passive_learning.wander_s > 0): its sim time, contacts, and
  /// every picture that taught the semantic memory (scene table index, labels).
  double passive_start_s{0}, passive_end_s{0};
  int passive_collisions{0};
  std::vector<std::pair<int, perception::LabelledImage>> learned_images;
  std::vector<std::string> privileges;
  std::string failure_reason;  // episode-level (sim_diverged: ...), "" if none
  double wall_time_s{0};
  EpisodeTimings timings;
  std::uint64_t trajectory_hash{0};
};

struct EpisodeHooks {
  /// Called after every control tick (e.g. to record video frames).
  std::function<void(const sim::World&, double stamp_s)> on_tick;
  /// Called with every observation the agent receives (e.g. to log sensor frames).
  std::function<void(const Observation&)> on_observation;
  /// Stop after this much sim time (render --video); infinite by default.
  double max_sim_s{1e18};
};

/// The home of episode `seed`: the scene generated from the seed's "scene" stream.
scenes::SceneSpec EpisodeScene(const scenarios::Scenario& scenario, long long seed);
/// Scene validity under physics: with every object a free body, the first object that after
/// `seconds` has moved more than 2 cm or tilted more than 0.25 rad ("name moved ... m"), or ""
/// when all rest where the scene put them.
std::string UnstableObject(const scenes::SceneSpec& spec, double seconds, double timestep_s);

/// The agent's parameters: the scenario's `agent` and `perception` sections, with what its
/// other sections set (queries.task, queries.remember_sightings, passive_learning) and the
/// robot's speed limits.
planning::AgentParams AgentParamsFor(const scenarios::Scenario& scenario,
                                     const robots::ShellyParams& robot);

/// The head camera's depth noise for a scenario's camera settings.
sim::DepthNoiseParams NoiseFor(const scenarios::CameraConfig& camera);

/// The scene and the robot as MJCF, sized for the scenario's camera and timestep; objects rest
/// kinematically with sim.max_simulated_objects carriers unless sim.sleep_radius_m is 0.
/// The robot a scenario names (robot.arm).
robots::ShellyParams RobotFor(const scenarios::Scenario& scenario);
/// The episode's MJCF: the scene with the scenario's robot.
MjcfModel EpisodeMjcf(const scenarios::Scenario& scenario, const scenes::SceneSpec& spec);

/// What the robot knows of kinds of objects: the recognizer and the word vectors.
struct AgentModels {
  AgentModels(perception::Recognizer r,  // NOLINT: a recognizer alone is a model set
              std::shared_ptr<const perception::WordVectors> w = nullptr)
      : recognizer(std::move(r)), words(std::move(w)) {}
  perception::Recognizer recognizer;
  std::shared_ptr<const perception::WordVectors> words;  // null: no semantic model
};

/// The recognizer of a models folder or file (RecognizerPath) and its word vectors
/// (WordVectorsPath), when that file exists. @throws std::runtime_error.
AgentModels LoadAgentModels(const std::string& folder_or_file);

/// Whether a scenario needs word vectors (a semantic policy among `policies`, or requests
/// worded with synonyms); the message says why, "" if not.
std::string NeedsWordVectors(const scenarios::Scenario& scenario,
                             const std::vector<std::string>& policies);

/// Picks the queries: `count` objects on distinct tables (when asked), in a seeded order,
/// among the objects on tables that `eligible` (if set) accepts by index in spec.objects.
std::vector<QueryRecord> PickQueries(const scenes::SceneSpec& spec,
                                     const scenarios::QueriesConfig& q, Rng* rng,
                                     const std::function<bool(int)>& eligible = nullptr);

/// The objects a query of `scenario` may ask for in `spec` (queries.targets): null for any
/// object, else a predicate on the index in spec.objects (the object's true-surface grasps,
/// eval/episode/true_grasps.h). It refers to `spec`, which must outlive it.
std::function<bool(int)> AskableTargets(const scenarios::Scenario& scenario,
                                        const scenes::SceneSpec& spec);

/// The queries episode `seed` will ask (no simulation; for rows of an episode that crashed).
std::vector<QueryRecord> PlannedQueries(const scenarios::Scenario& scenario, long long seed);

class EpisodeRun;

/// One episode in its phases, for the episodes of several policies on one seed. Nothing before
/// the first query asks the policy: the home, its check and the passive phase are the same for
/// every policy, so they can run once, and a forked copy of the process per policy switches to
/// it and runs the queries, with the trace RunEpisode gives (eval/run/episode_group.h).
class EpisodePhases {
 public:
  /// Builds the home and the agent with `policy`; what RunEpisode throws, this throws.
  EpisodePhases(const scenarios::Scenario& scenario, long long seed, const std::string& policy,
                const AgentModels& models, const EpisodeHooks& hooks = {});
  ~EpisodePhases();
  /// Settles and checks the home, then runs the passive phase; false if the episode ended there
  /// (Queries then gives the trace, every query with the reason).
  bool Prepare();
  /// Another policy takes over. From here the trace's wall time is Prepare's and this
  /// process's own (siblings forked before this one are not counted).
  /// @pre Prepare ran and Queries did not.
  void SwitchPolicy(const std::string& policy);
  /// Drops the head camera and its GL context (and the renderer's threads), for fork(); the
  /// next frame makes another, with the same pictures.
  void ReleaseCamera();
  /// The queries (none if Prepare failed) and the episode's trace.
  EpisodeTrace Queries();

 private:
  std::unique_ptr<EpisodeRun> run_;
};

/// Runs the episode in this process. Failures inside it (divergence) are recorded in the
/// trace; misuse (unknown policy, models missing a label) throws.
EpisodeTrace RunEpisode(const scenarios::Scenario& scenario, long long seed,
                        const std::string& policy, const AgentModels& models,
                        const EpisodeHooks& hooks = {});

}  // namespace seekbench::eval
