#include "eval/episode/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "core/geometry2d.h"
#include "eval/episode/ground_truth.h"
#include "eval/episode/models.h"
#include "eval/episode/scene_to_map.h"
#include "eval/episode/true_grasps.h"
#include "planning/table_views.h"
#include "robots/shelly.h"
#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "scenes/people.h"
#include "sim/sensors.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace {

// The scene table whose top contains `p` (grown by 0.3 m; the nearest of several), or -1.
int SceneTableAt(const scenes::SceneSpec& spec, const Pose2& p) {
  int best = -1;
  double best_d = 1e18;
  for (int i = 0; i < static_cast<int>(spec.tables.size()); ++i) {
    const auto& t = spec.tables[i];
    if (!InRect(t.pose, t.length_m, t.width_m, p.position(), 0.3)) continue;
    const double d = (p.position() - t.pose.position()).norm();
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

// Adds the wall time of its scope to *sum.
class ScopeTimer {
 public:
  explicit ScopeTimer(double* sum) : sum_(sum), start_(std::chrono::steady_clock::now()) {}
  ~ScopeTimer() {
    *sum_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  double* sum_;
  std::chrono::steady_clock::time_point start_;
};

void HashPose(std::uint64_t* h, const Pose2& p) {
  // Quantized to 1 um / 1 urad so the hash is stable across printing and tiny FP noise
  // cannot matter, while any real difference in motion does.
  const long long q[3] = {std::llround(p.x_m * 1e6), std::llround(p.y_m * 1e6),
                          std::llround(p.yaw_rad * 1e6)};
  *h = Fnv1a64(q, sizeof(q), *h);
}

// Whether object `i`'s centre is over `person`'s palms (within the tray's outline grown by
// kPalmMarginM, up to kOverPalmsM above it) and the hand lets it go.
constexpr double kPalmMarginM = 0.03, kOverPalmsM = 0.35;
constexpr double kKeepClearM = 0.6;  // people stand or sit this far from the robot's base
bool InPalms(const sim::World& world, const scenes::Person& person, int i, bool hand_free) {
  const int body = world.BodyId("obj_" + std::to_string(i));
  return scenes::OverPalms(person, world.Body(body).position_W, kPalmMarginM, 0.0, kOverPalmsM) &&
         (!hand_free || (world.attached_object() != i && !world.HandTouches(body)));
}

// The hand-over, once the hand has opened and gone: what rests in the person's palms (the
// target first) is theirs, and they put all of it away (out of the home). "delivered" if it is
// the target.
std::string DeliveredOutcome(sim::World* world, const scenes::SceneSpec& spec, QueryRecord* q) {
  const scenes::Person& person = spec.people.at(q->person);  // where they are now
  std::vector<int> in_palms;
  for (int i = 0; i < static_cast<int>(spec.objects.size()); ++i) {
    if (InPalms(*world, person, i, true)) in_palms.push_back(i);
  }
  if (in_palms.empty()) {
    const int body = world->BodyId("obj_" + std::to_string(q->target_index));
    const Eigen::Vector3d t = world->Body(body).position_W, c = scenes::PalmCentreW(person);
    char buf[200];
    std::snprintf(buf, sizeof(buf),
                  "nothing in %s's palms at (%.2f, %.2f, %.2f); the target at (%.2f, %.2f, "
                  "%.2f)%s",
                  person.name.c_str(), c.x(), c.y(), c.z(), t.x(), t.y(), t.z(),
                  world->HandTouches(body) || world->attached_object() == q->target_index
                      ? ", still in the hand"
                      : "");
    q->failure_detail = buf;
    return "nothing_delivered";
  }
  for (const int i : in_palms) world->RemoveObject(i);
  return std::count(in_palms.begin(), in_palms.end(), q->target_index) ? "delivered"
                                                                       : "wrong_object_delivered";
}

}  // namespace

planning::AgentParams AgentParamsFor(const scenarios::Scenario& scenario,
                                     const robots::ShellyParams& robot) {
  planning::AgentParams p = scenario.agent;
  p.follower.max_speed_mps = robot.max_speed_mps;
  p.follower.max_accel_mps2 = robot.max_accel_mps2;
  p.follower.max_yaw_rate_radps = robot.max_yaw_rate_radps;
  p.follower.max_yaw_accel_radps2 = robot.max_yaw_accel_radps2;
  p.remember_sightings = scenario.queries.remember_sightings;
  p.deliver = scenario.queries.task == scenarios::Task::kDeliver;
  p.rank_only = scenario.queries.task == scenarios::Task::kRank;
  p.semantic_buffer_images = scenario.passive_learning.buffer_images;
  p.keep_learning = scenario.passive_learning.keep_learning;
  return p;
}

sim::DepthNoiseParams NoiseFor(const scenarios::CameraConfig& c) {
  sim::DepthNoiseParams n;
  n.enabled = c.depth_noise == scenarios::DepthNoise::kKinect;
  return n;
}

scenes::SceneSpec EpisodeScene(const scenarios::Scenario& scenario, long long seed) {
  Rng scene_rng = Rng(static_cast<std::uint64_t>(seed)).Child("scene");
  scenes::SceneSpec spec = scenes::Generate(scenario.scene, &scene_rng);
  if (scenario.queries.task != scenarios::Task::kDeliver) return spec;
  // The people who ask for deliveries, where they are when the first query is asked.
  Rng rng = Rng(static_cast<std::uint64_t>(seed)).Child("people");
  const robots::ShellyParams robot;
  for (int k = 0; k < scenario.queries.people; ++k) {
    const bool seated = rng.Uniform(0.0, 1.0) < scenario.queries.seated_share;
    const Pose2 pose = scenes::SamplePersonPose(
        spec, seated, robot.base_radius_m, scenario.agent.handover_reach_m,
        scenario.agent.handover_approach_m, spec.robot_start.position(), kKeepClearM, &rng);
    spec.people.push_back({"person_" + std::to_string(k), pose, seated});
  }
  return spec;
}

std::string UnstableObject(const scenes::SceneSpec& spec, double seconds, double timestep_s) {
  scenes::MjcfOptions opt;
  opt.timestep_s = timestep_s;
  opt.offscreen_width = opt.offscreen_height = 64;
  const robots::ShellyParams robot;
  sim::World world(scenes::ToMjcf(spec, robot, opt), robot);  // every object a free body
  world.SetBasePose(spec.robot_start);
  std::vector<Eigen::Vector3d> placed;
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    placed.push_back(world.Body(world.BodyId("obj_" + std::to_string(i))).position_W);
  }
  if (world.Settle(seconds) != sim::StepStatus::kOk) return world.diverged_reason();
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    const sim::BodyPose p = world.Body(world.BodyId("obj_" + std::to_string(i)));
    const double moved = (p.position_W - placed[i]).norm();
    const double tilt =
        std::acos(std::clamp((p.orientation_W * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
    if (moved > 0.02 || tilt > 0.25) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), "%s moved %.3f m and tilted %.2f rad in %.1f s of physics",
                    spec.objects[i].name.c_str(), moved, tilt, seconds);
      return buf;
    }
  }
  return "";
}

robots::ShellyParams RobotFor(const scenarios::Scenario& scenario) {
  robots::ShellyParams robot;
  robot.arm = scenario.robot.arm;
  return robot;
}

MjcfModel EpisodeMjcf(const scenarios::Scenario& scenario, const scenes::SceneSpec& spec) {
  scenes::MjcfOptions mjcf;
  mjcf.timestep_s = scenario.sim.timestep_s;
  mjcf.offscreen_width = scenario.robot.camera.width;
  mjcf.offscreen_height = scenario.robot.camera.height;
  if (scenario.sim.sleep_radius_m > 0) mjcf.object_carriers = scenario.sim.max_simulated_objects;
  return scenes::ToMjcf(spec, RobotFor(scenario), mjcf);
}

AgentModels LoadAgentModels(const std::string& folder_or_file) {
  AgentModels m(LoadRecognizer(folder_or_file));
  const std::string words = WordVectorsPath(folder_or_file);
  if (std::filesystem::exists(words))
    m.words = std::make_shared<const perception::WordVectors>(perception::WordVectors::Open(words));
  return m;
}

std::string NeedsWordVectors(const scenarios::Scenario& scenario,
                             const std::vector<std::string>& policies) {
  for (const auto& p : policies) {
    if (p == "plsa" || p == "expected_time") return "policy '" + p + "' ranks by word vectors";
  }
  if (scenario.queries.wording != scenarios::Wording::kLabel)
    return "queries.wording: " +
           std::string(EnumName(scenario.queries.wording, scenarios::WordingNames())) +
           " asks in words the robot must understand";
  return "";
}

namespace {

// How the query names its object (queries.wording): the label in words, or a synonym.
std::string Wording(const std::string& category, scenarios::Wording wording, Rng* rng) {
  std::string label = category;
  std::replace(label.begin(), label.end(), '_', ' ');
  if (wording == scenarios::Wording::kLabel) return label;
  const auto& synonyms = scenes::FindCategory(category).synonyms;
  if (synonyms.empty() || (wording == scenarios::Wording::kMixed && rng->Uniform(0.0, 1.0) < 0.5))
    return label;
  return synonyms[rng->UniformInt(0, static_cast<int>(synonyms.size()) - 1)];
}

}  // namespace

std::vector<QueryRecord> PickQueries(const scenes::SceneSpec& spec,
                                     const scenarios::QueriesConfig& q, Rng* rng,
                                     const std::function<bool(int)>& eligible) {
  Rng wording_rng = rng->Child("wording");
  const auto askable = [&](int i) {
    return spec.objects[i].table >= 0 && (!eligible || eligible(i));
  };
  // Tables that hold at least one object that may be asked for, in a seeded order.
  std::vector<int> tables;
  for (int t = 0; t < static_cast<int>(spec.tables.size()); ++t) {
    for (int i = 0; i < static_cast<int>(spec.objects.size()); ++i) {
      if (spec.objects[i].table == t && askable(i)) {
        tables.push_back(t);
        break;
      }
    }
  }
  for (int i = static_cast<int>(tables.size()) - 1; i > 0; --i)
    std::swap(tables[i], tables[rng->UniformInt(0, i)]);
  std::vector<QueryRecord> out;
  // distinct_objects: every object on a table, once each, in a seeded order.
  std::vector<int> objects;
  for (int i = 0; i < static_cast<int>(spec.objects.size()); ++i) {
    if (askable(i)) objects.push_back(i);
  }
  if (q.distinct_objects) {
    for (int i = static_cast<int>(objects.size()) - 1; i > 0; --i)
      std::swap(objects[i], objects[rng->UniformInt(0, i)]);
  }
  for (int k = 0; k < q.count; ++k) {
    int obj;
    if (q.distinct_objects) {
      if (k >= static_cast<int>(objects.size())) break;
      obj = objects[k];
    } else {
      int table;
      if (q.distinct_containers) {
        if (k >= static_cast<int>(tables.size())) break;
        table = tables[k];
      } else {
        if (tables.empty()) break;
        table = tables[rng->UniformInt(0, static_cast<int>(tables.size()) - 1)];
      }
      std::vector<int> on;
      for (int i = 0; i < static_cast<int>(spec.objects.size()); ++i) {
        if (spec.objects[i].table == table && askable(i)) on.push_back(i);
      }
      obj = on[rng->UniformInt(0, static_cast<int>(on.size()) - 1)];
    }
    QueryRecord r;
    r.index = k;
    r.category = spec.objects[obj].category;
    r.request = Wording(r.category, q.wording, &wording_rng);
    r.target_object = spec.objects[obj].name;
    r.target_index = obj;
    r.target_table = spec.objects[obj].table;
    out.push_back(r);
  }
  return out;
}

std::function<bool(int)> AskableTargets(const scenarios::Scenario& scenario,
                                        const scenes::SceneSpec& spec) {
  if (scenario.queries.targets == scenarios::Targets::kAny) return nullptr;
  // Planned once per object, when first asked about.
  auto grid =
      std::make_shared<planning::OccupancyGrid>(PriorMapFromScene(spec), scenario.agent.grid);
  auto known = std::make_shared<std::vector<int>>(spec.objects.size(), -1);
  return [&spec, grid, known, robot = RobotFor(scenario), params = scenario.agent.grasp](int i) {
    int& k = (*known)[i];
    if (k < 0)
      k = !TrueSurfaceGrasps(spec, spec.objects[i], *grid, robot, params).candidates.empty();
    return k == 1;
  };
}

std::vector<QueryRecord> PlannedQueries(const scenarios::Scenario& scenario, long long seed) {
  const Rng root(static_cast<std::uint64_t>(seed));
  const scenes::SceneSpec spec = EpisodeScene(scenario, seed);
  Rng query_rng = root.Child("queries");
  return PickQueries(spec, scenario.queries, &query_rng, AskableTargets(scenario, spec));
}

namespace {

// @throws std::invalid_argument if `policy` (or the scenario's wording) needs word vectors
// and the models have none.
void RequireWordVectors(const scenarios::Scenario& scenario, const std::string& policy,
                        bool have_words) {
  if (const std::string why = NeedsWordVectors(scenario, {policy}); !why.empty() && !have_words) {
    throw std::invalid_argument(why + ", and the models have none (`seekbench semantics convert`)");
  }
}

scenes::SceneSpec CheckedScene(const scenarios::Scenario& scenario, long long seed,
                               const perception::Recognizer& models) {
  scenes::SceneSpec spec = EpisodeScene(scenario, seed);
  for (const auto& o : spec.objects) {
    const auto& labels = models.labels();
    if (std::find(labels.begin(), labels.end(), o.category) == labels.end()) {
      throw std::invalid_argument("the recognizer has no label '" + o.category +
                                  "'; retrain it with `seekbench train recognizer`");
    }
  }
  return spec;
}

}  // namespace

// One episode, as its phases: build the home, settle and check it, the passive phase, then each
// query (place the robot, run the agent, judge the outcome).
class EpisodeRun {
 public:
  // Builds the home: the scene, the world, the queries, the policy and the agent.
  EpisodeRun(const scenarios::Scenario& scenario, long long seed, const std::string& policy,
             const AgentModels& models, const EpisodeHooks& hooks);
  EpisodeTrace Run() {
    Prepare();
    return Queries();
  }
  // Settles and checks the home, then the passive phase; false if the episode ended there.
  bool Prepare();
  // The queries (after Prepare), and the trace.
  EpisodeTrace Queries();
  void SwitchPolicy(const std::string& policy);
  void ReleaseCamera() { camera_.reset(); }

 private:
  // The search policy `policy` (handed the oracle only if it declares a privilege); the trace's
  // privileges are its own and the scenario's.
  std::unique_ptr<planning::SearchPolicy> MakePolicy(const std::string& policy);
  // Every object must rest where the scene put it, and the world settle; else the episode ends
  // with the reason (false).
  bool SettleAndCheck(std::string* reason);
  // The PLSA's passive phase: the robot wanders and learns what stands where. False if the
  // simulation diverged.
  bool PassivePhase();
  enum class QueryEnd { kNext, kStopped, kDiverged };
  QueryEnd RunQuery(std::size_t qi);
  // The experimenter places the robot and tells it where (an initial pose, as in the thesis).
  void Place(std::size_t qi);
  // The query's outcome from the agent's state, with what the world holds at its end.
  void Judge(QueryRecord* q, bool timed_out);
  Observation Observe(bool want_rgbd);
  // Every object's true bounding box now (index as SceneSpec::objects).
  std::vector<TrueBox> ObjectBoxes() const;
  // What the judge follows from tick to tick: contacts under way, and a delivery's target.
  struct Watch {
    int target_body{-1};
    bool touching{false}, arm_touching{false};
    std::optional<PickWatch> pick;
    bool handed{false};   // the target reached the person's palms in the hand
    std::vector<std::string> carried_touches;  // what the target in the hand touched
    int person_body{-1};  // who asked, for a delivery
  };
  // Who asks query `qi` for a delivery (drawn; moved elsewhere since their last request if
  // people_move), recorded in it; where they hold out their hands, as they tell the robot.
  planning::Caller Ask(std::size_t qi);
  // One control tick of the agent and the world; records the trajectory (under query `qi`, -1
  // while learning passively), counts contacts begun with anything but the floor and the
  // target (the query's or the passive phase's), and follows the target's pick. False if the
  // simulation diverged.
  bool Tick(int qi, Watch* watch);
  // The stages the world shows after a tick of query `qi`: the target's pick and drops, the
  // arm's contacts.
  void WatchStages(QueryRecord* q, Watch* watch);
  void MarkRest(std::size_t from, const std::string& outcome);
  EpisodeTrace Finish(const std::string& reason);
  bool OutOfTime() const { return world_.time_s() - episode_start_ >= hooks_.max_sim_s - 1e-9; }

  const scenarios::Scenario& scenario_;
  const EpisodeHooks& hooks_;
  std::chrono::steady_clock::time_point wall_start_{std::chrono::steady_clock::now()};
  double prepare_wall_s_{0};     // Prepare's wall time
  std::string prepare_failure_;  // why the episode ended in Prepare, "" if it did not
  planning::PolicyOptions policy_options_;
  bool has_words_;
  const Rng root_;
  EpisodeTrace trace_;
  const scenes::SceneSpec& spec_{trace_.spec};
  const robots::ShellyParams robot_{RobotFor(scenario_)};
  sim::World world_;
  Rng noise_rng_, odo_rng_, start_rng_, people_rng_;
  std::vector<bool> asked_;  // per person: has asked before
  GroundTruth oracle_;
  std::unique_ptr<planning::Agent> agent_;
  std::unique_ptr<sim::HeadCamera> camera_;  // created on the first frame the agent asks for
  const sim::OdometryParams odometry_params_;
  std::optional<sim::Odometry> odometry_;
  sim::LaserParams laser_params_;
  std::optional<sim::TiltingLaser> tilting_;
  int steps_per_tick_{1};
  double laser_period_{1e18}, next_laser_s_{0}, episode_start_{0};
  std::uint64_t hash_{Fnv1a64("seekbench-trajectory", 20)};
  std::vector<TiltScanLine> lines_;
  Observation obs_;
};

EpisodeRun::EpisodeRun(const scenarios::Scenario& scenario, long long seed,
                       const std::string& policy, const AgentModels& agent_models,
                       const EpisodeHooks& hooks)
    : scenario_(scenario),
      hooks_(hooks),
      has_words_(agent_models.words != nullptr),
      root_(static_cast<std::uint64_t>(seed)),
      trace_([&] {
        EpisodeTrace t;
        t.spec = CheckedScene(scenario, seed, agent_models.recognizer);
        return t;
      }()),
      world_(EpisodeMjcf(scenario, trace_.spec), robot_),
      noise_rng_(root_.Child("sensor_noise")),
      odo_rng_(root_.Child("odometry")),
      start_rng_(root_.Child("query_start")),
      people_rng_(root_.Child("people_move")),
      asked_(trace_.spec.people.size(), false),
      oracle_(trace_.spec, &world_),
      odometry_params_{scenario.robot.odometry.translation_noise,
                       scenario.robot.odometry.rotation_noise,
                       scenario.robot.odometry.drift_yaw_per_m} {
  world_.SetBasePose(spec_.robot_start);
  Rng query_rng = root_.Child("queries");
  trace_.queries =
      PickQueries(spec_, scenario.queries, &query_rng, AskableTargets(scenario, spec_));
  policy_options_.fallback = scenario.semantics.fallback;
  policy_options_.temperature = scenario.semantics.temperature;
  policy_options_.travel_speed_mps = scenario.semantics.travel_speed_mps;
  policy_options_.inspection_s = scenario.semantics.inspection_s;
  const planning::PrivilegeSet swaps{scenario.privileges};
  const planning::AgentParams agent_params = AgentParamsFor(scenario, robot_);
  agent_ = std::make_unique<planning::Agent>(PriorMapFromScene(spec_, scenario.prior_map), robot_,
                                             agent_models.recognizer, MakePolicy(policy),
                                             agent_params, root_.Child("policy"));
  agent_->SetWordVectors(agent_models.words);
  agent_->GrantPrivileges(swaps.on.empty() ? nullptr : &oracle_, swaps);
  if (scenario.prior_map == scenarios::PriorMapKind::kRoomsAndTables) {
    for (int i = 0; i < static_cast<int>(spec_.tables.size()); ++i) {
      trace_.approach_poses.push_back(agent_->HasApproachPose(i) ? agent_->ApproachPose(i)
                                                                  : spec_.tables[i].pose);
    }
  } else {
    // The agent finds the tables itself: the judge's approach poses come from the full map.
    const planning::PriorMap full = PriorMapFromScene(spec_);
    planning::GridParams gp = agent_params.grid;
    gp.robot_radius_m = robot_.base_radius_m;
    const planning::OccupancyGrid grid(full, gp);
    for (const auto& t : full.tables) {
      const auto views = planning::TableViews(full, grid, t, agent_params.approach_distance_m);
      trace_.approach_poses.push_back(views.empty() ? t.pose : views.front());
    }
  }
}

std::unique_ptr<planning::SearchPolicy> EpisodeRun::MakePolicy(const std::string& policy) {
  auto search = planning::MakeSearchPolicy(
      policy, planning::DeclaredPrivileges(policy).empty() ? nullptr : &oracle_, policy_options_);
  trace_.privileges = search->privileges();
  const planning::PrivilegeSet swaps{scenario_.privileges};
  for (const auto& [name, p] : planning::PrivilegeNames()) {
    if (swaps.Has(p)) trace_.privileges.push_back(name);
  }
  return search;
}

void EpisodeRun::SwitchPolicy(const std::string& policy) {
  RequireWordVectors(scenario_, policy, has_words_);
  agent_->SetSearchPolicy(MakePolicy(policy));
  wall_start_ = std::chrono::steady_clock::now() -
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(prepare_wall_s_));
}

EpisodeTrace EpisodeRun::Finish(const std::string& reason) {
  const planning::Agent& agent = *agent_;
  trace_.failure_reason = reason;
  trace_.events = agent.events();
  // Event tables are the agent's; a table it found itself is the scene's table it lies on.
  if (!agent.map().complete) {
    for (auto& ev : trace_.events) {
      if (ev.table >= 0) ev.table = SceneTableAt(spec_, agent.map().tables[ev.table].pose);
    }
  }
  trace_.world_model = agent.world();
  trace_.learned_images = agent.learned_images();
  if (!agent.map().complete) {
    for (auto& [table, image] : trace_.learned_images)
      table = SceneTableAt(spec_, agent.map().tables[table].pose);
  }
  trace_.trajectory_hash = hash_;
  trace_.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  return trace_;
}

void EpisodeRun::MarkRest(std::size_t from, const std::string& outcome) {
  for (std::size_t k = from; k < trace_.queries.size(); ++k) {
    trace_.queries[k].outcome = outcome;
    trace_.queries[k].start_s = trace_.queries[k].end_s = world_.time_s();
    trace_.queries[k].first_event = trace_.queries[k].end_event = agent_->events().size();
  }
}

bool EpisodeRun::SettleAndCheck(std::string* reason) {
  std::string unstable;
  {
    ScopeTimer timer(&trace_.timings.stability_check_s);
    unstable = UnstableObject(spec_, 1.0, scenario_.sim.timestep_s);
  }
  if (!unstable.empty()) {
    MarkRest(0, "unstable_scene");
    *reason = "unstable_scene: " + unstable;
    return false;
  }
  world_.SetSleepRadius(scenario_.sim.sleep_radius_m);
  if (world_.Settle(scenario_.sim.settle_s) != sim::StepStatus::kOk) {
    MarkRest(0, "sim_diverged");
    *reason = world_.diverged_reason();
    return false;
  }
  odometry_.emplace(world_.BasePose(), odometry_params_);
  tilting_.emplace(robot_, laser_params_);
  steps_per_tick_ = std::max(
      1, static_cast<int>(std::lround(scenario_.sim.control_period_s / scenario_.sim.timestep_s)));
  laser_period_ = scenario_.robot.base_laser_hz > 0 ? 1.0 / scenario_.robot.base_laser_hz : 1e18;
  next_laser_s_ = world_.time_s();
  episode_start_ = world_.time_s();
  return true;
}

std::vector<TrueBox> EpisodeRun::ObjectBoxes() const {
  std::vector<TrueBox> boxes;
  for (std::size_t i = 0; i < spec_.objects.size(); ++i) {
    // The body's origin is its bounding box's centre (scenes/mjcf_writer.cc).
    const sim::BodyPose p = world_.Body(world_.BodyId("obj_" + std::to_string(i)));
    boxes.push_back({p.position_W, p.orientation_W, spec_.objects[i].size_m});
  }
  return boxes;
}

Observation EpisodeRun::Observe(bool want_rgbd) {
  Observation obs;
  obs.stamp_s = world_.time_s();
  obs.odometry = odometry_->estimate();
  obs.joints = world_.ReadJoints();
  if (obs.stamp_s + 1e-9 >= next_laser_s_) {
    next_laser_s_ += laser_period_;
    const Eigen::Isometry3d X_WL = world_.BasePose().ToIsometry() * robots::BaseLaserInBase(robot_);
    ScopeTimer timer(&trace_.timings.laser_s);
    obs.base_scan = sim::CastScan(world_, X_WL, laser_params_, obs.stamp_s, &noise_rng_);
  }
  if (want_rgbd) {
    ScopeTimer timer(&trace_.timings.render_s);
    if (!camera_) {
      camera_ = std::make_unique<sim::HeadCamera>(
          world_, robot_, sim::ParseGlBackend(scenario_.sim.render_backend),
          scenario_.robot.camera.width, scenario_.robot.camera.height,
          NoiseFor(scenario_.robot.camera));
    }
    obs.rgbd = camera_->Capture(world_, &noise_rng_);
  }
  obs.tilt_lines = std::move(lines_);
  lines_.clear();
  if (hooks_.on_observation) hooks_.on_observation(obs);
  return obs;
}

bool EpisodeRun::Tick(int qi, Watch* watch) {
  Command cmd;
  {
    ScopeTimer timer(&trace_.timings.agent_s);
    cmd = agent_->Step(obs_);
  }
  const double localization_error_m =
      (agent_->pose_estimate().position() - world_.BasePose().position()).norm();
  world_.ApplyCommand(cmd);
  if (cmd.tilt_sweep_min_max_speed) {
    const auto& sw = *cmd.tilt_sweep_min_max_speed;
    tilting_->MoveToAndSweepAtSpeed(sw.x(), sw.y(), sw.z());
  }
  for (int k = 0; k < steps_per_tick_; ++k) {
    if (tilting_->sweeping()) {
      ScopeTimer timer(&trace_.timings.laser_s);
      tilting_->Update(&world_, &noise_rng_, &lines_);
    }
    sim::StepStatus status;
    {
      ScopeTimer timer(&trace_.timings.physics_s);
      status = world_.Step(1);
    }
    if (status != sim::StepStatus::kOk) return false;
  }
  const Pose2 truth = world_.BasePose();
  odometry_->Update(truth, &odo_rng_);
  trace_.trajectory.push_back({world_.time_s(), qi, truth, odometry_->estimate(),
                               agent_->pose_estimate(), localization_error_m});
  HashPose(&hash_, truth);
  if (hooks_.on_tick) hooks_.on_tick(world_, world_.time_s());
  trace_.max_uncarried_objects = std::max(trace_.max_uncarried_objects, world_.uncarried());
  if (qi >= 0 && world_.uncarried() > 0) {
    QueryRecord& q = trace_.queries[qi];
    q.uncarried_objects = std::max(q.uncarried_objects, world_.uncarried());
    q.uncarried_s += steps_per_tick_ * scenario_.sim.timestep_s;
  }
  const std::vector<std::string> contacts = world_.RobotContactNames(watch->target_body);
  const bool touches = !contacts.empty();
  if (touches && !watch->touching) {
    if (qi < 0) {
      ++trace_.passive_collisions;
    } else {
      QueryRecord& q = trace_.queries[qi];
      ++q.collisions;
      std::string what;
      for (const auto& c : contacts) what += (what.empty() ? "" : ", ") + c;
      q.collision_log.emplace_back(world_.time_s(), what);
    }
  }
  watch->touching = touches;
  if (qi >= 0) WatchStages(&trace_.queries[qi], watch);
  obs_ = Observe(cmd.request_rgbd);
  return true;
}

void EpisodeRun::WatchStages(QueryRecord* q, Watch* watch) {
  const double t = world_.time_s();
  const std::vector<std::string> arm_contacts = world_.ArmContactNames(-1, watch->target_body);
  const bool arm = !arm_contacts.empty();
  if (arm && !watch->arm_touching) {
    ++q->stages.arm_collisions;
    std::string what;
    for (const auto& c : arm_contacts) what += (what.empty() ? "" : ", ") + c;
    q->stage_log.emplace_back(t, "arm contact (judge): " + what);
  }
  watch->arm_touching = arm;
  if (q->person >= 0) {
    // What the robot brings down onto the palms the person's hands close on.
    const scenes::Person& person = spec_.people[q->person];
    for (const int i : world_.ObjectsTouching(watch->person_body)) {
      if (!InPalms(world_, person, i, false)) continue;
      world_.GiveToPerson(i);
      q->stage_log.emplace_back(t, person.name + "'s hands close on " + spec_.objects[i].name);
    }
  }
  if (!watch->pick) return;
  // The hand brought the target over the palms: carried; from here on it is the person's.
  if (q->person >= 0 && !watch->handed && watch->pick->holding() &&
      InPalms(world_, spec_.people[q->person], q->target_index, false)) {
    watch->handed = true;
    watch->pick->HandOver();
    q->stages.carried_s = t - q->start_s;
    q->stage_log.emplace_back(t, "carried (judge): the target over the person's palms in the hand");
  }
  const bool in_hand =
      world_.attached_object() == q->target_index || world_.HandTouches(watch->target_body);
  // What the target in the hand runs into on the way (a door frame, a wall, the table): each
  // once while it is held.
  if (in_hand && watch->pick->holding() && !watch->handed) {
    for (const auto& name : world_.ContactNamesBesidesHand(watch->target_body)) {
      if (std::find(watch->carried_touches.begin(), watch->carried_touches.end(), name) !=
          watch->carried_touches.end()) {
        continue;
      }
      watch->carried_touches.push_back(name);
      q->stage_log.emplace_back(t, "the target in the hand touches " + name + " (judge)");
    }
  } else {
    watch->carried_touches.clear();
  }
  const double z = world_.Body(watch->target_body).position_W.z();
  switch (watch->pick->Update(t, z, in_hand)) {
    case PickWatch::Change::kPicked:
      q->stage_log.emplace_back(t, "picked (judge): the target lifted 5 cm and held 2 s");
      break;
    case PickWatch::Change::kDropped: {
      char buf[96];
      std::snprintf(buf, sizeof(buf), "dropped (judge): the target out of the hand at %.2f m", z);
      q->stage_log.emplace_back(t, buf);
      break;
    }
    case PickWatch::Change::kNone:
      break;
  }
  q->stages.picked_s = watch->pick->picked_s();
  q->stages.drops = watch->pick->drops();
}

bool EpisodeRun::PassivePhase() {
  trace_.passive_start_s = world_.time_s();
  Watch watch;
  watch.touching = world_.RobotContacts() > 0;
  agent_->StartPassiveLearning(scenario_.passive_learning.wander_s, world_.time_s());
  obs_ = Observe(false);
  while (agent_->state() == planning::QueryState::kLearning && !OutOfTime()) {
    if (!Tick(-1, &watch)) {
      MarkRest(0, "sim_diverged");
      return false;
    }
  }
  trace_.passive_end_s = world_.time_s();
  return true;
}

planning::Caller EpisodeRun::Ask(std::size_t qi) {
  QueryRecord& q = trace_.queries[qi];
  const int k = people_rng_.UniformInt(0, static_cast<int>(spec_.people.size()) - 1);
  scenes::Person& person = trace_.spec.people[k];
  if (asked_[k] && scenario_.queries.people_move) {
    scenes::SceneSpec others = spec_;
    others.people.erase(others.people.begin() + k);
    person.pose = scenes::SamplePersonPose(others, person.seated, robot_.base_radius_m,
                                           scenario_.agent.handover_reach_m,
                                           scenario_.agent.handover_approach_m,
                                           world_.BasePose().position(), kKeepClearM, &people_rng_);
    world_.PlacePerson(person.name, person.pose);
  }
  asked_[k] = true;
  q.person = k;
  q.person_pose = person.pose;
  char buf[160];
  std::snprintf(buf, sizeof(buf), "asked by %s, %s at (%.2f, %.2f) facing %.0f deg",
                person.name.c_str(), person.seated ? "seated" : "standing", person.pose.x_m,
                person.pose.y_m, person.pose.yaw_rad * 180 / M_PI);
  q.stage_log.emplace_back(world_.time_s(), buf);
  return planning::Caller{scenes::PalmCentreW(person), person.pose.yaw_rad};
}

void EpisodeRun::Place(std::size_t qi) {
  const bool passive = scenario_.passive_learning.wander_s > 0;
  if ((qi == 0 && !passive) || scenario_.queries.start == scenarios::QueryStart::kContinue) return;
  const Pose2 start = scenario_.queries.start == scenarios::QueryStart::kHome
                          ? spec_.robot_start
                          : scenes::SampleRobotStart(spec_, scenario_.scene.robot_clearance_m,
                                                     robot_.base_radius_m, &start_rng_);
  world_.SetBasePose(start);
  odometry_.emplace(start, odometry_params_);
  agent_->ResetLocalization();
}

EpisodeRun::QueryEnd EpisodeRun::RunQuery(std::size_t qi) {
  planning::Agent& agent = *agent_;
  QueryRecord& q = trace_.queries[qi];
  Place(qi);
  q.start_s = world_.time_s();
  q.start_pose = world_.BasePose();
  q.first_event = agent.events().size();
  Watch watch;
  watch.touching = world_.RobotContacts() > 0;
  watch.target_body = world_.BodyId("obj_" + std::to_string(q.target_index));
  watch.arm_touching = !world_.ArmContactNames(-1, watch.target_body).empty();
  q.objects_start_W = ObjectBoxes();
  if (scenario_.queries.task == scenarios::Task::kDeliver) {
    watch.pick.emplace(q.start_s, world_.Body(watch.target_body).position_W.z());
  }
  std::optional<planning::Caller> caller;
  if (scenario_.queries.task == scenarios::Task::kDeliver) {
    caller = Ask(qi);
    watch.person_body = world_.BodyId(spec_.people[q.person].name);
  }
  agent.StartQuery(q.request.empty() ? q.category : q.request, q.start_s, caller);
  q.sought_label = agent.sought_label();
  if (agent.map().complete) q.semantic_scores = agent.request_similarity();
  obs_ = Observe(false);
  bool timed_out = false;
  while (agent.state() == planning::QueryState::kSearching) {
    if (world_.time_s() - q.start_s > scenario_.queries.timeout_s) {
      timed_out = true;
      break;
    }
    if (OutOfTime()) break;
    if (!Tick(static_cast<int>(qi), &watch)) {
      q.end_s = world_.time_s();
      q.end_event = agent.events().size();
      q.outcome = "sim_diverged";
      MarkRest(qi + 1, "sim_diverged");
      return QueryEnd::kDiverged;
    }
  }
  for (std::size_t e = q.first_event; e < agent.events().size(); ++e) {
    if (agent.events()[e].type == planning::EventType::kFallback) {
      q.fallback = agent.events()[e].detail;
      break;
    }
  }
  q.end_s = world_.time_s();
  q.end_event = agent.events().size();
  if (watch.target_body >= 0) q.target_position_W = world_.Body(watch.target_body).position_W;
  q.objects_W = ObjectBoxes();
  for (std::size_t e = q.first_event; e < q.end_event; ++e) {
    q.stages.grasp_attempts += agent.events()[e].type == planning::EventType::kGrasped ||
                               agent.events()[e].type == planning::EventType::kGraspEmpty;
  }
  if (watch.pick && watch.pick->EndQuery() == PickWatch::Change::kDropped) {
    q.stage_log.emplace_back(q.end_s, "dropped (judge): the target out of the hand at the end");
    q.stages.drops = watch.pick->drops();
  }
  if (OutOfTime()) {
    q.outcome = "stopped";
    MarkRest(qi + 1, "stopped");
    return QueryEnd::kStopped;
  }
  Judge(&q, timed_out);
  return QueryEnd::kNext;
}

void EpisodeRun::Judge(QueryRecord* q, bool timed_out) {
  const planning::Agent& agent = *agent_;
  switch (agent.state()) {
    case planning::QueryState::kFound:
      q->outcome = "found";
      break;
    case planning::QueryState::kRanked:
      q->outcome = "ranked";
      break;
    case planning::QueryState::kDelivered:
      q->outcome = DeliveredOutcome(&world_, spec_, q);
      if (q->outcome == "delivered") q->stages.delivered_s = world_.time_s() - q->start_s;
      break;
    case planning::QueryState::kFailed:
      q->outcome = agent.failure_reason().substr(0, agent.failure_reason().find(':'));
      q->failure_detail = agent.failure_reason();
      break;
    default:
      q->outcome = "not_found";
  }
  if (timed_out) q->outcome = "timeout";
}

bool EpisodeRun::Prepare() {
  if (SettleAndCheck(&prepare_failure_) && scenario_.passive_learning.wander_s > 0 &&
      !PassivePhase()) {
    prepare_failure_ = world_.diverged_reason();
  }
  prepare_wall_s_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  return prepare_failure_.empty();
}

EpisodeTrace EpisodeRun::Queries() {
  if (!prepare_failure_.empty()) return Finish(prepare_failure_);
  for (std::size_t qi = 0; qi < trace_.queries.size(); ++qi) {
    const QueryEnd end = RunQuery(qi);
    if (end == QueryEnd::kDiverged) return Finish(world_.diverged_reason());
    if (end == QueryEnd::kStopped) break;
  }
  return Finish("");
}

EpisodePhases::EpisodePhases(const scenarios::Scenario& scenario, long long seed,
                             const std::string& policy, const AgentModels& models,
                             const EpisodeHooks& hooks)
    : run_((RequireWordVectors(scenario, policy, models.words != nullptr),
            std::make_unique<EpisodeRun>(scenario, seed, policy, models, hooks))) {}
EpisodePhases::~EpisodePhases() = default;
bool EpisodePhases::Prepare() { return run_->Prepare(); }
void EpisodePhases::SwitchPolicy(const std::string& policy) { run_->SwitchPolicy(policy); }
void EpisodePhases::ReleaseCamera() { run_->ReleaseCamera(); }
EpisodeTrace EpisodePhases::Queries() { return run_->Queries(); }

EpisodeTrace RunEpisode(const scenarios::Scenario& scenario, long long seed,
                        const std::string& policy, const AgentModels& agent_models,
                        const EpisodeHooks& hooks) {
  RequireWordVectors(scenario, policy, agent_models.words != nullptr);
  return EpisodeRun(scenario, seed, policy, agent_models, hooks).Run();
}

}  // namespace seekbench::eval
