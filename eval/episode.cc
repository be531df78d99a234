#include "eval/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/geometry2d.h"
#include "eval/ground_truth.h"
#include "eval/scene_to_map.h"
#include "eval/train_recognizer.h"
#include "planning/table_views.h"
#include "robots/shelly.h"
#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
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

// The hand-over: the object nearest the gripper, if one is between the fingers, goes to the
// person (out of the home). "delivered" if it was the target.
std::string DeliveredOutcome(sim::World* world, const scenes::SceneSpec& spec, QueryRecord* q) {
  const Eigen::Vector3d g = world->GripperPositionW();
  int held = -1;
  double best = 0.12;  // m from the finger tips to the object's centre
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    const double d = (world->Body(world->BodyId("obj_" + std::to_string(i))).position_W - g).norm();
    if (d < best) best = d, held = static_cast<int>(i);
  }
  if (held < 0) {
    const Eigen::Vector3d t =
        world->Body(world->BodyId("obj_" + std::to_string(q->target_index))).position_W;
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  "nothing between the fingers at (%.2f, %.2f, %.2f); the target at (%.2f, %.2f, "
                  "%.2f)",
                  g.x(), g.y(), g.z(), t.x(), t.y(), t.z());
    q->failure_detail = buf;
    return "nothing_delivered";
  }
  world->RemoveObject(held);
  return held == q->target_index ? "delivered" : "wrong_object_delivered";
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
  return scenes::Generate(scenario.scene, &scene_rng);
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

MjcfModel EpisodeMjcf(const scenarios::Scenario& scenario, const scenes::SceneSpec& spec) {
  scenes::MjcfOptions mjcf;
  mjcf.timestep_s = scenario.sim.timestep_s;
  mjcf.offscreen_width = scenario.robot.camera.width;
  mjcf.offscreen_height = scenario.robot.camera.height;
  if (scenario.sim.sleep_radius_m > 0) mjcf.object_carriers = scenario.sim.max_simulated_objects;
  return scenes::ToMjcf(spec, robots::ShellyParams{}, mjcf);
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
                                     const scenarios::QueriesConfig& q, Rng* rng) {
  Rng wording_rng = rng->Child("wording");
  // Tables that hold at least one object, in a seeded order.
  std::vector<int> tables;
  for (int t = 0; t < static_cast<int>(spec.tables.size()); ++t) {
    for (const auto& o : spec.objects) {
      if (o.table == t) {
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
    if (spec.objects[i].table >= 0) objects.push_back(i);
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
        table = tables[rng->UniformInt(0, static_cast<int>(tables.size()) - 1)];
      }
      std::vector<int> on;
      for (int i = 0; i < static_cast<int>(spec.objects.size()); ++i) {
        if (spec.objects[i].table == table) on.push_back(i);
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

std::vector<QueryRecord> PlannedQueries(const scenarios::Scenario& scenario, long long seed) {
  const Rng root(static_cast<std::uint64_t>(seed));
  const scenes::SceneSpec spec = EpisodeScene(scenario, seed);
  Rng query_rng = root.Child("queries");
  return PickQueries(spec, scenario.queries, &query_rng);
}

EpisodeTrace RunEpisode(const scenarios::Scenario& scenario, long long seed,
                        const std::string& policy, const AgentModels& agent_models,
                        const EpisodeHooks& hooks) {
  const perception::Recognizer& models = agent_models.recognizer;
  if (const std::string why = NeedsWordVectors(scenario, {policy});
      !why.empty() && !agent_models.words) {
    throw std::invalid_argument(why + ", and the models have none (`seekbench semantics convert`)");
  }
  const auto wall_start = std::chrono::steady_clock::now();
  EpisodeTrace trace;
  const Rng root(static_cast<std::uint64_t>(seed));
  trace.spec = EpisodeScene(scenario, seed);
  const scenes::SceneSpec& spec = trace.spec;
  for (const auto& o : spec.objects) {
    const auto& labels = models.labels();
    if (std::find(labels.begin(), labels.end(), o.category) == labels.end()) {
      throw std::invalid_argument("the recognizer has no label '" + o.category +
                                  "'; retrain it with `seekbench train recognizer`");
    }
  }

  const robots::ShellyParams robot;
  sim::World world(EpisodeMjcf(scenario, spec), robot);
  world.SetBasePose(spec.robot_start);

  Rng noise_rng = root.Child("sensor_noise");
  Rng odo_rng = root.Child("odometry");
  Rng query_rng = root.Child("queries");
  trace.queries = PickQueries(spec, scenario.queries, &query_rng);

  const GroundTruth oracle(spec, &world);
  planning::PolicyOptions policy_options;
  policy_options.fallback = scenario.semantics.fallback;
  policy_options.temperature = scenario.semantics.temperature;
  policy_options.travel_speed_mps = scenario.semantics.travel_speed_mps;
  policy_options.inspection_s = scenario.semantics.inspection_s;
  // Only a policy that declares a privilege is handed the oracle.
  auto search = planning::MakeSearchPolicy(
      policy, planning::DeclaredPrivileges(policy).empty() ? nullptr : &oracle, policy_options);
  trace.privileges = search->privileges();
  const planning::PrivilegeSet swaps{scenario.privileges};
  for (const auto& [name, p] : planning::PrivilegeNames()) {
    if (swaps.Has(p)) trace.privileges.push_back(name);
  }
  const planning::AgentParams agent_params = AgentParamsFor(scenario, robot);
  planning::Agent agent(PriorMapFromScene(spec, scenario.prior_map), robot, models,
                        std::move(search), agent_params, root.Child("policy"));
  agent.SetWordVectors(agent_models.words);
  agent.GrantPrivileges(swaps.on.empty() ? nullptr : &oracle, swaps);
  if (scenario.prior_map == scenarios::PriorMapKind::kRoomsAndTables) {
    for (int i = 0; i < static_cast<int>(spec.tables.size()); ++i) {
      trace.approach_poses.push_back(agent.ApproachPose(i));
    }
  } else {
    // The agent finds the tables itself: the judge's approach poses come from the full map.
    const planning::PriorMap full = PriorMapFromScene(spec);
    planning::GridParams gp = agent_params.grid;
    gp.robot_radius_m = robot.base_radius_m;
    const planning::OccupancyGrid grid(full, gp);
    for (const auto& t : full.tables) {
      const auto views = planning::TableViews(full, grid, t, agent_params.approach_distance_m);
      trace.approach_poses.push_back(views.empty() ? t.pose : views.front());
    }
  }

  std::uint64_t hash = Fnv1a64("seekbench-trajectory", 20);
  auto finish = [&](const std::string& reason) {
    trace.failure_reason = reason;
    trace.events = agent.events();
    // Event tables are the agent's; a table it found itself is the scene's table it lies on.
    if (!agent.map().complete) {
      for (auto& ev : trace.events) {
        if (ev.table >= 0) ev.table = SceneTableAt(spec, agent.map().tables[ev.table].pose);
      }
    }
    trace.world_model = agent.world();
    trace.learned_images = agent.learned_images();
    if (!agent.map().complete) {
      for (auto& [table, image] : trace.learned_images)
        table = SceneTableAt(spec, agent.map().tables[table].pose);
    }
    trace.trajectory_hash = hash;
    trace.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return trace;
  };
  auto mark_rest = [&](std::size_t from, const std::string& outcome) {
    for (std::size_t k = from; k < trace.queries.size(); ++k) {
      trace.queries[k].outcome = outcome;
      trace.queries[k].start_s = trace.queries[k].end_s = world.time_s();
      trace.queries[k].first_event = trace.queries[k].end_event = agent.events().size();
    }
  };

  // Every object must rest where the scene put it (scene validity under physics).
  std::string unstable;
  {
    ScopeTimer timer(&trace.timings.stability_check_s);
    unstable = UnstableObject(spec, 1.0, scenario.sim.timestep_s);
  }
  if (!unstable.empty()) {
    mark_rest(0, "unstable_scene");
    return finish("unstable_scene: " + unstable);
  }
  world.SetSleepRadius(scenario.sim.sleep_radius_m);
  if (world.Settle(scenario.sim.settle_s) != sim::StepStatus::kOk) {
    mark_rest(0, "sim_diverged");
    return finish(world.diverged_reason());
  }
  std::unique_ptr<sim::HeadCamera> camera;  // created on the first frame the agent asks for
  const sim::OdometryParams odometry_params{scenario.robot.odometry.translation_noise,
                                            scenario.robot.odometry.rotation_noise,
                                            scenario.robot.odometry.drift_yaw_per_m};
  sim::Odometry odometry(world.BasePose(), odometry_params);
  sim::LaserParams laser_params;
  sim::TiltingLaser tilting(robot, laser_params);
  const int steps_per_tick = std::max(
      1, static_cast<int>(std::lround(scenario.sim.control_period_s / scenario.sim.timestep_s)));
  const double laser_period =
      scenario.robot.base_laser_hz > 0 ? 1.0 / scenario.robot.base_laser_hz : 1e18;
  double next_laser_s = world.time_s();
  const double episode_start = world.time_s();

  auto observe = [&](bool want_rgbd, std::vector<TiltScanLine>* lines) {
    Observation obs;
    obs.stamp_s = world.time_s();
    obs.odometry = odometry.estimate();
    obs.joints = world.ReadJoints();
    if (obs.stamp_s + 1e-9 >= next_laser_s) {
      next_laser_s += laser_period;
      const Eigen::Isometry3d X_WL = world.BasePose().ToIsometry() * robots::BaseLaserInBase(robot);
      ScopeTimer timer(&trace.timings.laser_s);
      obs.base_scan = sim::CastScan(world, X_WL, laser_params, obs.stamp_s, &noise_rng);
    }
    if (want_rgbd) {
      ScopeTimer timer(&trace.timings.render_s);
      if (!camera) {
        camera = std::make_unique<sim::HeadCamera>(
            world, robot, sim::ParseGlBackend(scenario.sim.render_backend),
            scenario.robot.camera.width, scenario.robot.camera.height,
            NoiseFor(scenario.robot.camera));
      }
      obs.rgbd = camera->Capture(world, &noise_rng);
    }
    obs.tilt_lines = std::move(*lines);
    lines->clear();
    if (hooks.on_observation) hooks.on_observation(obs);
    return obs;
  };

  std::vector<TiltScanLine> lines;
  Observation obs;
  // One control tick of the agent and the world; records the trajectory (under query `qi`,
  // -1 while learning passively) and counts contacts begun with anything but the floor and
  // `target_body`. False if the simulation diverged.
  auto tick = [&](int qi, int target_body, bool* touching, int* collisions,
                  std::vector<std::pair<double, std::string>>* collision_log) {
    Command cmd;
    {
      ScopeTimer timer(&trace.timings.agent_s);
      cmd = agent.Step(obs);
    }
    const double localization_error_m =
        (agent.pose_estimate().position() - world.BasePose().position()).norm();
    world.ApplyCommand(cmd);
    if (cmd.tilt_sweep_min_max_speed) {
      const auto& sw = *cmd.tilt_sweep_min_max_speed;
      tilting.MoveToAndSweepAtSpeed(sw.x(), sw.y(), sw.z());
    }
    for (int k = 0; k < steps_per_tick; ++k) {
      if (tilting.sweeping()) {
        ScopeTimer timer(&trace.timings.laser_s);
        tilting.Update(&world, &noise_rng, &lines);
      }
      sim::StepStatus status;
      {
        ScopeTimer timer(&trace.timings.physics_s);
        status = world.Step(1);
      }
      if (status != sim::StepStatus::kOk) return false;
    }
    const Pose2 truth = world.BasePose();
    odometry.Update(truth, &odo_rng);
    trace.trajectory.push_back({world.time_s(), qi, truth, odometry.estimate(),
                                agent.pose_estimate(), localization_error_m});
    HashPose(&hash, truth);
    if (hooks.on_tick) hooks.on_tick(world, world.time_s());
    trace.max_uncarried_objects = std::max(trace.max_uncarried_objects, world.uncarried());
    if (qi >= 0 && world.uncarried() > 0) {
      QueryRecord& q = trace.queries[qi];
      q.uncarried_objects = std::max(q.uncarried_objects, world.uncarried());
      q.uncarried_s += steps_per_tick * scenario.sim.timestep_s;
    }
    const std::vector<std::string> contacts = world.RobotContactNames(target_body);
    const bool touches = !contacts.empty();
    if (touches && !*touching) {
      ++*collisions;
      std::string what;
      for (const auto& c : contacts) what += (what.empty() ? "" : ", ") + c;
      if (collision_log) collision_log->emplace_back(world.time_s(), what);
    }
    *touching = touches;
    obs = observe(cmd.request_rgbd, &lines);
    return true;
  };

  if (scenario.passive_learning.wander_s > 0) {
    // The PLSA's passive phase: the robot wanders and learns what stands where.
    trace.passive_start_s = world.time_s();
    bool touching = world.RobotContacts() > 0;
    agent.StartPassiveLearning(scenario.passive_learning.wander_s, world.time_s());
    obs = observe(false, &lines);
    while (agent.state() == planning::QueryState::kLearning &&
           world.time_s() - episode_start < hooks.max_sim_s - 1e-9) {
      if (!tick(-1, -1, &touching, &trace.passive_collisions, nullptr)) {
        mark_rest(0, "sim_diverged");
        return finish(world.diverged_reason());
      }
    }
    trace.passive_end_s = world.time_s();
  }

  Rng start_rng = root.Child("query_start");
  const bool passive = scenario.passive_learning.wander_s > 0;
  for (std::size_t qi = 0; qi < trace.queries.size(); ++qi) {
    QueryRecord& q = trace.queries[qi];
    if ((qi > 0 || passive) && scenario.queries.start != scenarios::QueryStart::kContinue) {
      // The experimenter places the robot and tells it where (an initial pose, as in the thesis).
      const Pose2 start = scenario.queries.start == scenarios::QueryStart::kHome
                              ? spec.robot_start
                              : scenes::SampleRobotStart(spec, scenario.scene.robot_clearance_m,
                                                         robot.base_radius_m, &start_rng);
      world.SetBasePose(start);
      odometry = sim::Odometry(start, odometry_params);
      agent.ResetLocalization();
    }
    q.start_s = world.time_s();
    q.start_pose = world.BasePose();
    q.first_event = agent.events().size();
    bool touching = world.RobotContacts() > 0;
    agent.StartQuery(q.request.empty() ? q.category : q.request, q.start_s);
    q.sought_label = agent.sought_label();
    if (agent.map().complete) q.semantic_scores = agent.request_similarity();
    obs = observe(false, &lines);
    bool timed_out = false;
    const int target_body = world.BodyId("obj_" + std::to_string(q.target_index));
    while (agent.state() == planning::QueryState::kSearching) {
      if (world.time_s() - q.start_s > scenario.queries.timeout_s) {
        timed_out = true;
        break;
      }
      if (world.time_s() - episode_start >= hooks.max_sim_s - 1e-9) break;
      if (!tick(static_cast<int>(qi), target_body, &touching, &q.collisions, &q.collision_log)) {
        q.end_s = world.time_s();
        q.end_event = agent.events().size();
        q.outcome = "sim_diverged";
        mark_rest(qi + 1, "sim_diverged");
        return finish(world.diverged_reason());
      }
    }
    for (std::size_t e = q.first_event; e < agent.events().size(); ++e) {
      if (agent.events()[e].type == planning::EventType::kFallback) {
        q.fallback = agent.events()[e].detail;
        break;
      }
    }
    q.end_s = world.time_s();
    q.end_event = agent.events().size();
    const int body = world.BodyId("obj_" + std::to_string(q.target_index));
    if (body >= 0) q.target_position_W = world.Body(body).position_W;
    for (std::size_t i = 0; i < spec.objects.size(); ++i) {
      // The body's origin is its bounding box's centre (scenes/mjcf_writer.cc).
      const sim::BodyPose p = world.Body(world.BodyId("obj_" + std::to_string(i)));
      q.objects_W.push_back({p.position_W, p.orientation_W, spec.objects[i].size_m});
    }
    if (world.time_s() - episode_start >= hooks.max_sim_s - 1e-9) {
      q.outcome = "stopped";
      mark_rest(qi + 1, "stopped");
      break;
    }
    switch (agent.state()) {
      case planning::QueryState::kFound:
        q.outcome = "found";
        break;
      case planning::QueryState::kRanked:
        q.outcome = "ranked";
        break;
      case planning::QueryState::kDelivered:
        q.outcome = DeliveredOutcome(&world, spec, &q);
        break;
      case planning::QueryState::kFailed:
        q.outcome = agent.failure_reason().substr(0, agent.failure_reason().find(':'));
        q.failure_detail = agent.failure_reason();
        break;
      default:
        q.outcome = "not_found";
    }
    if (timed_out) q.outcome = "timeout";
  }
  return finish("");
}

}  // namespace seekbench::eval
