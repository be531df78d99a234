#include "scenarios/scenario.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "core/rng.h"
#include "core/yaml_util.h"

namespace seekbench::scenarios {
namespace {

void CheckName(YamlMap* m, const std::string& key, const std::string& value,
               const std::vector<std::string>& known) {
  if (std::find(known.begin(), known.end(), value) != known.end()) return;
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  m->Fail(key, "one of {" + list + "}, got '" + value + "'");
}

}  // namespace

SeedRange ParseSeedRange(const std::string& text, const std::string& where) {
  static const std::regex kRange(R"(^\s*(\d+)\s*\.\.\s*(\d+)\s*$)"), kOne(R"(^\s*(\d+)\s*$)");
  std::smatch m;
  SeedRange r;
  try {
    if (std::regex_match(text, m, kRange)) {
      r.first = std::stoll(m[1]);
      r.last = std::stoll(m[2]);
    } else if (std::regex_match(text, m, kOne)) {
      r.first = r.last = std::stoll(m[1]);
    } else {
      throw ConfigError(where + ": expected a seed range like 0..9 or a seed like 7, got '" + text +
                        "'");
    }
  } catch (const std::out_of_range&) {
    throw ConfigError(where + ": seed out of range in '" + text + "'");
  }
  if (r.last < r.first) throw ConfigError(where + ": empty seed range '" + text + "'");
  return r;
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides,
                      const LoadOptions& options) {
  YAML::Node root = LoadYamlFile(path);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  ApplyOverrides(&root, overrides);
  YamlMap top(root, path);
  Scenario s;
  s.source_file = path;
  top.Get("name", &s.name);
  if (s.name.empty()) top.Fail("name", "a non-empty scenario name");
  if (!std::regex_match(s.name, std::regex("^[A-Za-z0-9_.-]+$"))) {
    top.Fail("name", "letters, digits, '_', '-' or '.' only (it names the output folder)");
  }
  {
    YamlMap scene = top.Child("scene");
    scene.Get("generator", &s.scene.generator);
    CheckName(&scene, "generator", s.scene.generator, options.known_generators);
    scene.GetInRange("objects_per_table", &s.scene.objects_per_table, 1, 4);
    scene.GetInRange("size_jitter", &s.scene.size_jitter, 0.0, 0.3);
    scene.GetInRange("color_jitter", &s.scene.color_jitter, 0.0, 0.3);
    scene.GetInRange("rooms", &s.scene.rooms, 1, 12);
    scene.Get("room_types", &s.scene.room_types);
    if (!s.scene.room_types.empty() &&
        static_cast<int>(s.scene.room_types.size()) != s.scene.rooms) {
      scene.Fail("room_types",
                 "one type per room (scene.rooms = " + std::to_string(s.scene.rooms) + ")");
    }
    if (scene.Has("tables_per_room")) {
      std::vector<int> range;
      scene.Get("tables_per_room", &range);
      if (range.size() != 2 || range[0] < 0 || range[0] > range[1] || range[1] > 6) {
        scene.Fail("tables_per_room", "[min, max] with 0 <= min <= max <= 6");
      }
      s.scene.min_tables_per_room = range[0];
      s.scene.max_tables_per_room = range[1];
    }
    scene.GetInRange("misplaced_rate", &s.scene.misplaced_rate, 0.0, 1.0);
    scene.Get("prior", &s.scene.prior);
    if (!s.scene.prior.empty() && !std::filesystem::is_regular_file(s.scene.prior)) {
      scene.Fail("prior", "a home prior YAML file that exists");
    }
    scene.GetInRange("door_width_m", &s.scene.door_width_m, 0.76, 3.0);
    scene.Get("unique_categories", &s.scene.unique_categories);
    {
      YamlMap hz = scene.Child("hazards");
      scenes::HazardParams& h = s.scene.hazards;
      hz.GetInRange("closed_doors", &h.closed_doors, 0, 20);
      hz.Get("closed_door_names", &h.closed_door_names);
      hz.GetInRange("people_in_doorways", &h.people_in_doorways, 0, 20);
      hz.GetInRange("floor_boxes", &h.floor_boxes, 0, 30);
      hz.CheckNoUnknownKeys();
    }
    scene.CheckNoUnknownKeys();
  }
  {
    YamlMap robot = top.Child("robot");
    YamlMap cam = robot.Child("camera");
    cam.GetInRange("width", &s.robot.camera.width, 32, 1920);
    cam.GetInRange("height", &s.robot.camera.height, 24, 1080);
    cam.GetOneOf("depth_noise", &s.robot.camera.depth_noise, {"kinect", "none"});
    cam.CheckNoUnknownKeys();
    YamlMap odo = robot.Child("odometry");
    odo.GetInRange("translation_noise", &s.robot.odometry.translation_noise, 0.0, 0.5);
    odo.GetInRange("rotation_noise", &s.robot.odometry.rotation_noise, 0.0, 0.5);
    odo.GetInRange("drift_yaw_per_m", &s.robot.odometry.drift_yaw_per_m, -0.1, 0.1);
    odo.CheckNoUnknownKeys();
    robot.GetInRange("base_laser_hz", &s.robot.base_laser_hz, 0.0, 50.0);
    robot.CheckNoUnknownKeys();
  }
  top.GetOneOf("prior_map", &s.prior_map, {"rooms_and_tables", "rooms", "none"});
  {
    YamlMap q = top.Child("queries");
    q.GetInRange("count", &s.queries.count, 1, 20);
    q.Get("distinct_containers", &s.queries.distinct_containers);
    q.Get("distinct_objects", &s.queries.distinct_objects);
    q.GetInRange("timeout_s", &s.queries.timeout_s, 1.0, 36000.0);
    q.GetOneOf("start", &s.queries.start, {"random", "home", "continue"});
    q.Get("remember_sightings", &s.queries.remember_sightings);
    q.GetOneOf("task", &s.queries.task, {"find", "deliver", "rank"});
    q.GetOneOf("wording", &s.queries.wording, {"label", "synonym", "mixed"});
    q.CheckNoUnknownKeys();
  }
  {
    YamlMap pl = top.Child("passive_learning");
    pl.GetInRange("wander_s", &s.passive_learning.wander_s, 0.0, 36000.0);
    pl.GetInRange("buffer_images", &s.passive_learning.buffer_images, 1, 10000);
    pl.Get("keep_learning", &s.passive_learning.keep_learning);
    pl.CheckNoUnknownKeys();
  }
  {
    YamlMap sem = top.Child("semantics");
    sem.GetOneOf("fallback", &s.semantics.fallback, {"random", "tsp", "frontier"});
    sem.GetInRange("temperature", &s.semantics.temperature, 1e-4, 100.0);
    sem.GetInRange("travel_speed_mps", &s.semantics.travel_speed_mps, 0.01, 5.0);
    sem.GetInRange("inspection_s", &s.semantics.inspection_s, 0.0, 600.0);
    sem.CheckNoUnknownKeys();
  }
  {
    YamlMap pc = top.Child("perception");
    PerceptionConfig& c = s.perception;
    pc.Get("attention", &c.attention);
    pc.GetInRange("cloud_stride", &c.cloud_stride, 1, 8);
    pc.GetInRange("plane_inlier_m", &c.plane_inlier_m, 0.001, 0.05);
    pc.GetInRange("cluster_tolerance_m", &c.cluster_tolerance_m, 0.002, 0.1);
    pc.GetInRange("min_cluster_points", &c.min_cluster_points, 1, 100000);
    pc.GetInRange("geometry_weight", &c.geometry_weight, 0.0, 10.0);
    pc.GetInRange("appearance_weight", &c.appearance_weight, 0.0, 10.0);
    if (c.geometry_weight + c.appearance_weight <= 0)
      pc.Fail("appearance_weight", "a value > 0 when geometry_weight is 0");
    pc.GetInRange("top_k", &c.top_k, 1, 20);
    pc.GetInRange("min_confidence", &c.min_confidence, 0.0, 1.0);
    pc.GetInRange("min_likely_confidence", &c.min_likely_confidence, 0.0, 1.0);
    pc.Get("glimpses", &c.glimpses);
    pc.CheckNoUnknownKeys();
  }
  if (top.Has("policies")) {
    const YAML::Node list = top.raw("policies");
    s.policies.clear();
    if (list.IsScalar()) {
      // "random,tsp" from the command line.
      std::string text = list.Scalar();
      for (std::size_t a = 0; a <= text.size();) {
        const std::size_t b = std::min(text.find(',', a), text.size());
        if (b > a) s.policies.push_back(text.substr(a, b - a));
        a = b + 1;
      }
      top.Get("policies", &text);
    } else {
      top.Get("policies", &s.policies);
    }
    if (s.policies.empty()) top.Fail("policies", "a non-empty list of policy names");
    for (const auto& p : s.policies) CheckName(&top, "policies", p, options.known_policies);
  }
  if (s.prior_map != "rooms_and_tables" &&
      std::find(s.policies.begin(), s.policies.end(), "ground_truth") != s.policies.end()) {
    top.Fail(top.Has("policies") ? "policies" : "prior_map",
             "no ground_truth policy with prior_map: " + s.prior_map +
                 " (it names a table of the prior map, which has none); list the policies");
  }
  if (top.Has("seeds")) {
    std::string text;
    top.Get("seeds", &text);
    const YAML::Node n = top.raw("seeds");
    s.seeds =
        ParseSeedRange(text, path + ":" + std::to_string(n.Mark().line + 1) + ": key 'seeds'");
  }
  {
    YamlMap sim = top.Child("sim");
    sim.GetInRange("timestep_s", &s.sim.timestep_s, 0.0002, 0.01);
    sim.GetInRange("control_period_s", &s.sim.control_period_s, 0.01, 0.5);
    sim.GetInRange("settle_s", &s.sim.settle_s, 0.0, 10.0);
    sim.GetOneOf("render_backend", &s.sim.render_backend, {"osmesa", "egl"});
    sim.GetInRange("sleep_radius_m", &s.sim.sleep_radius_m, 0.0, 100.0);
    sim.GetInRange("max_simulated_objects", &s.sim.max_simulated_objects, 1, 64);
    sim.CheckNoUnknownKeys();
  }
  top.Get("metrics_exclude_inspection_time", &s.metrics_exclude_inspection_time);
  top.CheckNoUnknownKeys();
  return s;
}

std::string ResolvedYaml(const Scenario& s) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << s.name;
  e << YAML::Key << "scene" << YAML::Value << YAML::BeginMap << YAML::Key << "generator"
    << YAML::Value << s.scene.generator << YAML::Key << "objects_per_table" << YAML::Value
    << s.scene.objects_per_table << YAML::Key << "size_jitter" << YAML::Value << s.scene.size_jitter
    << YAML::Key << "color_jitter" << YAML::Value << s.scene.color_jitter << YAML::Key << "rooms"
    << YAML::Value << s.scene.rooms << YAML::Key << "room_types" << YAML::Value << YAML::Flow
    << s.scene.room_types << YAML::Key << "misplaced_rate" << YAML::Value << s.scene.misplaced_rate
    << YAML::Key << "prior" << YAML::Value << s.scene.prior << YAML::Key << "door_width_m"
    << YAML::Value << s.scene.door_width_m;
  if (s.scene.min_tables_per_room >= 0) {
    e << YAML::Key << "tables_per_room" << YAML::Value << YAML::Flow
      << std::vector<int>{s.scene.min_tables_per_room, s.scene.max_tables_per_room};
  }
  if (s.scene.hazards.any()) {
    const scenes::HazardParams& h = s.scene.hazards;
    e << YAML::Key << "hazards" << YAML::Value << YAML::BeginMap << YAML::Key << "closed_doors"
      << YAML::Value << h.closed_doors << YAML::Key << "closed_door_names" << YAML::Value
      << YAML::Flow << h.closed_door_names << YAML::Key << "people_in_doorways" << YAML::Value
      << h.people_in_doorways << YAML::Key << "floor_boxes" << YAML::Value << h.floor_boxes
      << YAML::EndMap;
  }
  e << YAML::EndMap;
  e << YAML::Key << "robot" << YAML::Value << YAML::BeginMap << YAML::Key << "camera" << YAML::Value
    << YAML::BeginMap << YAML::Key << "width" << YAML::Value << s.robot.camera.width << YAML::Key
    << "height" << YAML::Value << s.robot.camera.height << YAML::Key << "depth_noise" << YAML::Value
    << s.robot.camera.depth_noise << YAML::EndMap << YAML::Key << "odometry" << YAML::Value
    << YAML::BeginMap << YAML::Key << "translation_noise" << YAML::Value
    << s.robot.odometry.translation_noise << YAML::Key << "rotation_noise" << YAML::Value
    << s.robot.odometry.rotation_noise << YAML::Key << "drift_yaw_per_m" << YAML::Value
    << s.robot.odometry.drift_yaw_per_m << YAML::EndMap << YAML::Key << "base_laser_hz"
    << YAML::Value << s.robot.base_laser_hz << YAML::EndMap;
  e << YAML::Key << "prior_map" << YAML::Value << s.prior_map;
  e << YAML::Key << "queries" << YAML::Value << YAML::BeginMap << YAML::Key << "count"
    << YAML::Value << s.queries.count << YAML::Key << "distinct_containers" << YAML::Value
    << s.queries.distinct_containers << YAML::Key << "distinct_objects" << YAML::Value
    << s.queries.distinct_objects << YAML::Key << "timeout_s" << YAML::Value << s.queries.timeout_s
    << YAML::Key << "start" << YAML::Value << s.queries.start << YAML::Key << "remember_sightings"
    << YAML::Value << s.queries.remember_sightings << YAML::Key << "task" << YAML::Value
    << s.queries.task << YAML::Key << "wording" << YAML::Value << s.queries.wording << YAML::EndMap;
  e << YAML::Key << "passive_learning" << YAML::Value << YAML::BeginMap << YAML::Key << "wander_s"
    << YAML::Value << s.passive_learning.wander_s << YAML::Key << "buffer_images" << YAML::Value
    << s.passive_learning.buffer_images << YAML::Key << "keep_learning" << YAML::Value
    << s.passive_learning.keep_learning << YAML::EndMap;
  e << YAML::Key << "semantics" << YAML::Value << YAML::BeginMap << YAML::Key << "fallback"
    << YAML::Value << s.semantics.fallback << YAML::Key << "temperature" << YAML::Value
    << s.semantics.temperature << YAML::Key << "travel_speed_mps" << YAML::Value
    << s.semantics.travel_speed_mps << YAML::Key << "inspection_s" << YAML::Value
    << s.semantics.inspection_s << YAML::EndMap;
  const PerceptionConfig& pc = s.perception;
  e << YAML::Key << "perception" << YAML::Value << YAML::BeginMap << YAML::Key << "attention"
    << YAML::Value << pc.attention << YAML::Key << "cloud_stride" << YAML::Value << pc.cloud_stride
    << YAML::Key << "plane_inlier_m" << YAML::Value << pc.plane_inlier_m << YAML::Key
    << "cluster_tolerance_m" << YAML::Value << pc.cluster_tolerance_m << YAML::Key
    << "min_cluster_points" << YAML::Value << pc.min_cluster_points << YAML::Key
    << "geometry_weight" << YAML::Value << pc.geometry_weight << YAML::Key << "appearance_weight"
    << YAML::Value << pc.appearance_weight << YAML::Key << "top_k" << YAML::Value << pc.top_k
    << YAML::Key << "min_confidence" << YAML::Value << pc.min_confidence << YAML::Key
    << "min_likely_confidence" << YAML::Value << pc.min_likely_confidence << YAML::Key << "glimpses"
    << YAML::Value << pc.glimpses << YAML::EndMap;
  e << YAML::Key << "policies" << YAML::Value << YAML::Flow << s.policies;
  e << YAML::Key << "seeds" << YAML::Value
    << (std::to_string(s.seeds.first) + ".." + std::to_string(s.seeds.last));
  e << YAML::Key << "sim" << YAML::Value << YAML::BeginMap << YAML::Key << "timestep_s"
    << YAML::Value << s.sim.timestep_s << YAML::Key << "control_period_s" << YAML::Value
    << s.sim.control_period_s << YAML::Key << "settle_s" << YAML::Value << s.sim.settle_s
    << YAML::Key << "sleep_radius_m" << YAML::Value << s.sim.sleep_radius_m << YAML::Key
    << "max_simulated_objects" << YAML::Value << s.sim.max_simulated_objects << YAML::Key
    << "render_backend" << YAML::Value << s.sim.render_backend << YAML::EndMap;
  e << YAML::Key << "metrics_exclude_inspection_time" << YAML::Value
    << s.metrics_exclude_inspection_time;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::string ScenarioHash(const Scenario& s) {
  Scenario copy = s;
  copy.seeds = SeedRange{};
  copy.policies.clear();
  const std::string yaml = ResolvedYaml(copy);
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx",
                static_cast<unsigned long long>(Fnv1a64(yaml.data(), yaml.size())));
  return buf;
}

}  // namespace seekbench::scenarios
