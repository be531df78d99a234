// `seekbench scene preview|stats`.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/json.h"
#include "eval/cli/verbs.h"
#include "eval/episode/episode.h"
#include "eval/episode/load.h"
#include "eval/report/topdown.h"
#include "robots/shelly.h"
#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "scenes/scene_json.h"
#include "sim/renderer.h"
#include "sim/video.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace fs = std::filesystem;
namespace {

// A settled world of `spec` with the robot at its start, rendered from camera `name`.
RgbImage RenderSettled(const scenes::SceneSpec& spec, const MjcfModel& mjcf,
                       const robots::ShellyParams& robot, const std::string& camera,
                       sim::GlBackend backend, int w, int h) {
  sim::World world(mjcf, robot);
  world.SetBasePose(spec.robot_start);
  if (world.Settle(0.5) != sim::StepStatus::kOk) throw std::runtime_error(world.diverged_reason());
  sim::Renderer renderer(world.model(), backend, w, h);
  sim::RenderedFrame frame;
  renderer.Render(world.data(), world.CameraId(camera), sim::RenderRequest{true, false, false},
                  &frame);
  return frame.rgb;
}

}  // namespace

int ScenePreviewVerb(const SceneArgs& a) {
  scenarios::Scenario scenario = LoadScenarioFile(a.scenario, a.overrides);
  scenario.robot.camera.width = std::max(scenario.robot.camera.width, 1024);
  scenario.robot.camera.height = std::max(scenario.robot.camera.height, 768);
  const scenes::SceneSpec spec = EpisodeScene(scenario, a.seed);
  // Every object a free body, so MuJoCo's own viewer shows the home as it is (episodes rest
  // far objects kinematically; see sim/resting_objects.h).
  scenario.sim.sleep_radius_m = 0;
  const MjcfModel mjcf = EpisodeMjcf(scenario, spec);
  fs::create_directories(a.out);
  WriteFileAtomically(a.out + "/scene.json", scenes::SceneToJson(spec));
  scenes::WriteMjcfFiles(mjcf, a.out, "scene.xml");
  EpisodeTrace trace;
  trace.spec = spec;
  WriteTopDown(trace, scenario.name + " / seed " + std::to_string(a.seed) + " (" + spec.name + ")",
               a.out + "/topdown.png", /*label_objects=*/true);
  sim::WritePng(a.out + "/view.png",
                RenderSettled(spec, mjcf, RobotFor(scenario), "three_quarter",
                              sim::ParseGlBackend(scenario.sim.render_backend), 1024, 768));
  std::cerr << "seekbench: wrote " << a.out
            << "/{topdown.png, view.png, scene.json, scene.xml} and " << mjcf.assets.size()
            << " mesh and texture files\n";
  return 0;
}

int SceneStatsVerb(const SceneArgs& a) {
  const scenarios::Scenario scenario = LoadScenarioFile(a.scenario, a.overrides);
  const scenes::SceneSpec spec = EpisodeScene(scenario, a.seed);
  std::map<std::string, int> rooms, categories, containers, groups;
  int misplaced = 0;
  for (const auto& r : spec.rooms) ++rooms[r.type];
  for (const auto& t : spec.tables) ++containers[t.kind];
  for (const auto& o : spec.objects) {
    ++categories[o.category];
    ++groups[scenes::FindCategory(o.category).group];
    misplaced += o.misplaced;
  }
  if (a.json) {
    const auto json_map = [](const std::map<std::string, int>& m) {
      Json out = Json::object();
      for (const auto& [k, v] : m) out[k] = v;
      return out;
    };
    Json j;
    j["scene"] = spec.name;
    j["seed"] = a.seed;
    j["rooms"] = spec.rooms.size();
    j["doors"] = spec.doors.size();
    j["tables"] = spec.tables.size();
    j["furniture"] = spec.furniture.size();
    j["objects"] = spec.objects.size();
    j["misplaced"] = misplaced;
    j["area_m2"] = spec.footprint.width() * spec.footprint.depth();
    j["by_room_type"] = json_map(rooms);
    j["by_container"] = json_map(containers);
    j["by_group"] = json_map(groups);
    j["by_category"] = json_map(categories);
    std::cout << DumpJson(j) << std::endl;
    return 0;
  }
  std::cout << spec.name << " (seed " << a.seed << "): " << spec.rooms.size() << " rooms, "
            << spec.doors.size() << " doors, " << spec.tables.size() << " tables, "
            << spec.furniture.size() << " other furniture, " << spec.objects.size() << " objects ("
            << misplaced << " misplaced), " << spec.footprint.width() * spec.footprint.depth()
            << " m2\n";
  for (const auto& [title, m] : {std::pair{"room types", &rooms},
                                 {"containers", &containers},
                                 {"object groups", &groups},
                                 {"categories", &categories}}) {
    std::cout << "  " << title << ":";
    for (const auto& [k, v] : *m) std::cout << " " << k << " " << v << ";";
    std::cout << "\n";
  }
  return 0;
}

}  // namespace seekbench::eval
