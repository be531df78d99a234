#pragma once
/// A scenario: everything one episode needs besides the seed and the policy. Strict YAML
/// (unknown keys, wrong types and out-of-range values name file, line and key), layered as
/// defaults in code -> file -> key=value overrides.

#include <string>
#include <vector>

#include "core/params.h"
#include "planning/agent_params.h"
#include "planning/privileged.h"
#include "robots/shelly.h"
#include "scenes/generate.h"

namespace seekbench::scenarios {

struct SeedRange {
  long long first{0};
  long long last{9};  // inclusive
  int count() const { return static_cast<int>(last - first + 1); }
  bool Contains(long long seed) const { return seed >= first && seed <= last; }
  /// "0..9", as ParseSeedRange reads it.
  std::string Text() const { return std::to_string(first) + ".." + std::to_string(last); }
};

/// "0..9", "7" -> SeedRange. @throws ConfigError (with `where` as the message prefix).
SeedRange ParseSeedRange(const std::string& text, const std::string& where);

/// The head camera's depth noise: the Kinect model (sim/sensors.h) or none.
enum class DepthNoise { kKinect, kNone };
const EnumNames<DepthNoise>& DepthNoiseNames();

struct CameraConfig {
  int width{640};
  int height{480};
  DepthNoise depth_noise{DepthNoise::kKinect};
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("width", &width, 32, 1920);
    a->Visit("height", &height, 24, 1080);
    a->VisitEnum("depth_noise", &depth_noise, DepthNoiseNames());
  }
};

struct OdometryConfig {
  double translation_noise{0.01};
  double rotation_noise{0.01};
  double drift_yaw_per_m{0.0001};  // systematic; scan matching corrects it
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("translation_noise", &translation_noise, 0.0, 0.5);
    a->Visit("rotation_noise", &rotation_noise, 0.0, 0.5);
    a->Visit("drift_yaw_per_m", &drift_yaw_per_m, -0.1, 0.1);
  }
};

/// robot.arm: "4dof" (the thesis' arm, the default), "5dof" (with a wrist roll) or "7dof"
/// (robots/shelly.h).
const EnumNames<robots::ArmKind>& ArmKindNames();

struct RobotConfig {
  robots::ArmKind arm{robots::ArmKind::k4Dof};
  CameraConfig camera;
  OdometryConfig odometry;
  double base_laser_hz{5.0};
  template <class Archive>
  void Serialize(Archive* a) {
    a->VisitEnum("arm", &arm, ArmKindNames());
    a->Section("camera", &camera);
    a->Section("odometry", &odometry);
    a->Visit("base_laser_hz", &base_laser_hz, 0.0, 50.0);
  }
};

/// What the robot is told of the home a priori (eval/episode/scene_to_map.h): walls, doors, rooms
/// and tables; without the tables; or nothing but the footprint.
enum class PriorMapKind { kRoomsAndTables, kRooms, kNone };
const EnumNames<PriorMapKind>& PriorMapKindNames();

/// "find": a query ends when the robot reports the object (the thesis' search tests);
/// "deliver": it grasps it, carries it back to where the query was asked and hands it over;
/// "rank": the robot only names the table it would search first (the thesis' ch. 4 test:
/// success = the first-ranked table holds the object), without moving.
enum class Task { kFind, kDeliver, kRank };
const EnumNames<Task>& TaskNames();

/// Where each query starts: "random" places the robot at a new random free pose (as the
/// thesis did, ch. 9) and tells it that pose; "home" puts it back at the scene's start pose
/// (ch. 8: every search from the entrance); "continue" starts where the last query ended.
enum class QueryStart { kRandom, kHome, kContinue };
const EnumNames<QueryStart>& QueryStartNames();

/// How a query names its object: "label" (the catalog label, "cereal box"), "synonym" (one
/// of the catalog's other words for it, at random: "cornflakes"; words the recognizer never
/// outputs) or "mixed" (label or synonym, even odds). The robot reads it as plain English.
enum class Wording { kLabel, kSynonym, kMixed };
const EnumNames<Wording>& WordingNames();

/// Which objects a query may ask for: "any" object on a table, or only those the robot's arm
/// can take ("graspable"): the harness plans grasps on the object's true surface as the agent
/// plans them, the base on the home's free floor (eval/episode/true_grasps.h), and tables
/// holding none are passed over. A fetch benchmark asks for what its robot can lift, as
/// HomeRobot's OVMM draws its objects from graspable categories.
enum class Targets { kAny, kGraspable };
const EnumNames<Targets>& TargetsNames();

struct QueriesConfig {
  int count{5};
  bool distinct_containers{true};
  /// Each query a different object (drawn from all objects on tables; overrides
  /// distinct_containers), as the thesis' 20 queries of ch. 4.
  bool distinct_objects{false};
  double timeout_s{300.0};  // sim time per query
  QueryStart start{QueryStart::kRandom};
  /// Keep what the robot recognized on tables from one query to the next (its world model's
  /// memory); off, each query starts from the prior map alone, as the thesis tested.
  bool remember_sightings{false};
  Task task{Task::kFind};
  Wording wording{Wording::kLabel};
  Targets targets{Targets::kAny};
  /// Deliveries (task deliver): the people living in the home (scenes/people.h), this share of
  /// them seated; each query is asked by one of them, drawn at random, who has gone somewhere
  /// else since their last request if people_move.
  int people{1};
  double seated_share{0.5};
  bool people_move{true};
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("count", &count, 1, 20);
    a->Visit("distinct_containers", &distinct_containers);
    a->Visit("distinct_objects", &distinct_objects);
    a->Visit("timeout_s", &timeout_s, 1.0, 36000.0);
    a->VisitEnum("start", &start, QueryStartNames());
    a->Visit("remember_sightings", &remember_sightings);
    a->VisitEnum("task", &task, TaskNames());
    a->VisitEnum("wording", &wording, WordingNames());
    a->VisitEnum("targets", &targets, TargetsNames());
    a->Visit("people", &people, 1, 8);
    a->Visit("seated_share", &seated_share, 0.0, 1.0);
    a->Visit("people_move", &people_move);
  }
};

/// The PLSA's passive learning (thesis ch. 4 sec. 4): before the first query the robot
/// wanders the home for wander_s, taking pictures of the tables it sees (cognitive attention:
/// 80% of the contour, closer than 2 m, at most one a second per table); each table keeps the
/// labels of its last buffer_images pictures. keep_learning: pictures taken during the queries
/// (glimpses, inspections) update the memory too, so it carries across queries.
struct PassiveLearningConfig {
  double wander_s{0.0};
  int buffer_images{30};
  bool keep_learning{true};
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("wander_s", &wander_s, 0.0, 36000.0);
    a->Visit("buffer_images", &buffer_images, 1, 10000);
    a->Visit("keep_learning", &keep_learning);
  }
};

/// The informed policies (plsa, plsa_direct, expected_time): what they fall back to when the
/// semantic memory cannot rank (a query of unknown words, an empty query, no table seen), and
/// expected_time's model: P(table) = softmax(SS / temperature), travel at travel_speed_mps,
/// inspection_s per table inspected. The temperature is fitted on training seeds
/// (`seekbench fit temperature`), never on the evaluated ones.
struct SemanticsConfig {
  std::string fallback{"tsp"};
  double temperature{0.05};
  double travel_speed_mps{0.35};
  double inspection_s{5.0};
  template <class Archive>
  void Serialize(Archive* a) {
    a->VisitOneOf("fallback", &fallback, {"random", "tsp", "frontier"});
    a->Visit("temperature", &temperature, 1e-4, 100.0);
    a->Visit("travel_speed_mps", &travel_speed_mps, 0.01, 5.0);
    a->Visit("inspection_s", &inspection_s, 0.0, 600.0);
  }
};

/// The scenario's `perception` section: the agent's perception of one view
/// (perception/inspect.h: attention, tabletop segmentation, recognition) and the executive's
/// acceptance thresholds. Every key is a field of Scenario::agent, bound here and nowhere else.
struct PerceptionSection {
  planning::AgentParams* agent;
  template <class Archive>
  void Serialize(Archive* a) {
    perception::InspectParams& in = agent->inspect;
    a->Visit("attention", &in.use_attention);  // crop each view to the attended table
    a->Visit("cloud_stride", &in.cloud_stride, 1, 8);
    a->Section("attention_region", &in.attention);
    a->Section("tabletop", &in.tabletop);
    a->Section("recognizer", &in.recognizer);
    a->Require(in.recognizer.geometry_weight + in.recognizer.appearance_weight > 0, "recognizer",
               "geometry_weight + appearance_weight > 0");
    a->Visit("min_confidence", &agent->min_confidence, 0.0, 1.0);
    a->Visit("min_likely_confidence", &agent->min_likely_confidence, 0.0, 1.0);
    a->Visit("verify_views", &agent->verify_views, 1, 20);  // places looked from per visit
    a->Visit("sweep_frames", &agent->sweep_frames, 1, 8);   // frames across a long table
    a->Visit("verify_s", &agent->verify_s, 0.0, 600.0);     // no new view this long into a visit
    a->Visit("glimpses", &agent->glimpses);  // look at tables seen while driving; divert
  }
};

struct SimConfig {
  double timestep_s{0.002};
  double control_period_s{0.05};
  double settle_s{1.0};
  std::string render_backend{"osmesa"};  // osmesa | egl
  /// Objects at rest farther than this from the robot rest kinematically and cost no physics
  /// (sim::World::SetSleepRadius); 0: every object is a free body simulated all the time.
  double sleep_radius_m{0.35};
  /// How many objects near the robot can be simulated at once (carriers); a near object left
  /// without one does not collide (the timeline notes it). A parked carrier still costs a free
  /// body's physics every step: 8 made 6 ch. 9 episodes 6% slower than 4 (71.3 vs 67.4 s),
  /// with the same results; none of the 300 ch. 9 bench episodes left an object uncarried.
  int max_simulated_objects{4};
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("timestep_s", &timestep_s, 0.0002, 0.01);
    a->Visit("control_period_s", &control_period_s, 0.01, 0.5);
    a->Visit("settle_s", &settle_s, 0.0, 10.0);
    a->VisitOneOf("render_backend", &render_backend, {"osmesa", "egl"});
    a->Visit("sleep_radius_m", &sleep_radius_m, 0.0, 100.0);
    a->Visit("max_simulated_objects", &max_simulated_objects, 1, 64);
  }
};

struct Scenario {
  std::string name;
  std::string source_file;
  scenes::SceneParams scene;
  RobotConfig robot;
  PriorMapKind prior_map{PriorMapKind::kRoomsAndTables};
  QueriesConfig queries;
  PassiveLearningConfig passive_learning;
  SemanticsConfig semantics;
  /// The agent's tunables: the `agent` section, and the `perception` section for perception
  /// and acceptance. queries.remember_sightings, queries.task and passive_learning set the
  /// rest (eval::AgentParamsFor).
  planning::AgentParams agent;
  /// Modules swapped for ground truth, for ablations (planning/privileged.h); recorded in the
  /// rows. Empty: none.
  std::vector<planning::Privilege> privileges;
  std::vector<std::string> policies{"random", "tsp", "ground_truth"};
  SeedRange seeds;  // what a run evaluates (0..99 for reported figures)
  /// Where the scenario's choices (thresholds, temperatures, weights) are fitted: 100 and up,
  /// never overlapping the evaluated seeds. A run's `seeds` lie all inside it (a training run)
  /// or all outside it. Not part of the hash (it does not change an episode).
  SeedRange training_seeds{100, 119};
  SimConfig sim;
  bool metrics_exclude_inspection_time{true};
  /// Every section but name, policies and seeds (LoadScenario and ResolvedYaml add those).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Section("scene", &scene);
    a->Section("robot", &robot);
    a->VisitEnum("prior_map", &prior_map, PriorMapKindNames());
    a->Section("queries", &queries);
    a->Section("passive_learning", &passive_learning);
    a->Section("semantics", &semantics);
    PerceptionSection perception{&agent};
    a->Section("perception", &perception);
    a->Section("agent", &agent);
    a->Section("sim", &sim);
    a->VisitEnumList("privileges", &privileges, planning::PrivilegeNames());
    a->Visit("metrics_exclude_inspection_time", &metrics_exclude_inspection_time);
  }
};

/// What the loader checks names against (the policy registry lives in planning/).
struct LoadOptions {
  std::vector<std::string> known_policies;
};

/// Loads `path`, applies `overrides` ("a.b=value"), validates. @throws ConfigError.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides,
                      const LoadOptions& options);

/// The fully resolved scenario as YAML (written next to every result; hashed for its key).
std::string ResolvedYaml(const Scenario& s);
/// Hex FNV-1a of ResolvedYaml without the seed range (seeds do not change an episode).
std::string ScenarioHash(const Scenario& s);

}  // namespace seekbench::scenarios
