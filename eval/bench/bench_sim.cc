// `seekbench bench sim`: the harness against bare MuJoCo on the same generated apartment.
//  - physics: World::Step (with its divergence checks) vs a bare mj_step loop on the same
//    MJCF (and mujoco-testspeed where installed);
//  - rendering: HeadCamera-style RGB + metric depth through sim::Renderer vs a bare
//    mjv_updateScene + mjr_render + mjr_readPixels loop, same camera, size and backend;
//  - a full episode (all queries) of one policy: sim seconds per wall second on this core.

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <utility>

#include "core/json.h"
#include "eval/bench/bench.h"
#include "eval/episode/episode.h"
#include "eval/episode/load.h"
#include "eval/episode/models.h"
#include "eval/report/summary_format.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "sim/gl_context.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

// The robot drives in a slow circle so contacts and sensors see a moving scene.
Command Drive(const robots::ShellyParams& robot) {
  Command c;
  c.vx_mps = 0.2;
  c.wz_radps = 0.15;
  c.head_tilt_rad = 0.35;
  c.arm_rad = robots::ArmFoldVector(robot);
  return c;
}

double BareStepsPerSecond(const std::string& xml_path, const scenes::SceneSpec& spec, int steps) {
  char err[1000] = "";
  mjModel* m = mj_loadXML(xml_path.c_str(), nullptr, err, sizeof(err));
  if (!m) throw std::runtime_error(std::string("bench: ") + err);
  mjData* d = mj_makeData(m);
  // Same start state as the harness: base pose, fold pose, the same drive controls.
  const int jx = mj_name2id(m, mjOBJ_JOINT, "base_x"), jy = mj_name2id(m, mjOBJ_JOINT, "base_y"),
            jyaw = mj_name2id(m, mjOBJ_JOINT, "base_yaw");
  d->qpos[m->jnt_qposadr[jx]] = spec.robot_start.x_m;
  d->qpos[m->jnt_qposadr[jy]] = spec.robot_start.y_m;
  d->qpos[m->jnt_qposadr[jyaw]] = spec.robot_start.yaw_rad;
  const robots::ShellyParams robot;
  const robots::ArmQ fold = robots::ArmFold(robot);
  for (std::size_t i = 0; i < robots::ArmJoints(robot.arm).size(); ++i) {
    const char* name = robots::ArmJoints(robot.arm)[i].name;
    d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, name)]] = fold[i];
    d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, name)] = fold[i];
  }
  const double yaw = spec.robot_start.yaw_rad;
  d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "base_vx")] = 0.2 * std::cos(yaw);
  d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "base_vy")] = 0.2 * std::sin(yaw);
  d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "base_wz")] = 0.15;
  d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "head_tilt")] = 0.35;
  mj_forward(m, d);
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) mj_step(m, d);
  const double rate = steps / Seconds(t0);
  mj_deleteData(d);
  mj_deleteModel(m);
  return rate;
}

double HarnessStepsPerSecond(const MjcfModel& xml, const scenes::SceneSpec& spec, int steps) {
  const robots::ShellyParams robot;
  sim::World world(xml, robot);
  world.SetBasePose(spec.robot_start);
  world.ApplyCommand(Drive(robot));
  const auto t0 = Clock::now();
  // The harness steps in control ticks of 25 steps, re-applying the command each tick.
  for (int i = 0; i < steps; i += 25) {
    world.ApplyCommand(Drive(robot));
    if (world.Step(25) != sim::StepStatus::kOk)
      throw std::runtime_error("bench: " + world.diverged_reason());
  }
  return steps / Seconds(t0);
}

std::optional<double> TestspeedStepsPerSecond(const std::string& xml_path, int steps) {
  if (std::system("command -v mujoco-testspeed >/dev/null 2>&1") != 0) return std::nullopt;
  const std::string cmd =
      "mujoco-testspeed " + xml_path + " " + std::to_string(steps) + " 1 0 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return std::nullopt;
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof(buf), p)) out += buf;
  pclose(p);
  std::smatch m;
  if (std::regex_search(out, m, std::regex(R"(Steps per second\s*:\s*([0-9.]+))")))
    return std::stod(m[1]);
  return std::nullopt;
}

struct RenderRates {
  double bare_fps, harness_fps;
};

RenderRates RenderFps(const MjcfModel& xml, const scenes::SceneSpec& spec, int frames, int w, int h,
                      sim::GlBackend backend) {
  const robots::ShellyParams robot;
  sim::World world(xml, robot);
  world.SetBasePose(spec.robot_start);
  world.ApplyCommand(Drive(robot));
  world.Step(250);
  const int cam = world.CameraId(robots::ShellyNames::kCamera);
  // Harness path.
  sim::Renderer renderer(world.model(), backend, w, h);
  sim::RenderedFrame out;
  renderer.Render(world.data(), cam, {true, true, false}, &out);  // warm-up
  auto t0 = Clock::now();
  for (int i = 0; i < frames; ++i) renderer.Render(world.data(), cam, {true, true, false}, &out);
  const double harness = frames / Seconds(t0);
  // Bare path: MuJoCo's own calls only, on a context of the same backend.
  auto gl = sim::GlContext::Create(backend, w, h);
  mjvScene scn;
  mjvOption opt;
  mjvCamera camera;
  mjrContext con;
  mjv_defaultScene(&scn);
  mjv_defaultOption(&opt);
  mjv_defaultCamera(&camera);
  mjr_defaultContext(&con);
  mjv_makeScene(world.model(), &scn, 4000);
  mjr_makeContext(world.model(), &con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = cam;
  std::vector<unsigned char> rgb(3 * w * h);
  std::vector<float> depth(w * h);
  const mjrRect vp{0, 0, w, h};
  mjv_updateScene(world.model(), world.data(), &opt, nullptr, &camera, mjCAT_ALL, &scn);
  mjr_render(vp, &scn, &con);
  mjr_readPixels(rgb.data(), depth.data(), vp, &con);
  t0 = Clock::now();
  for (int i = 0; i < frames; ++i) {
    mjv_updateScene(world.model(), world.data(), &opt, nullptr, &camera, mjCAT_ALL, &scn);
    mjr_render(vp, &scn, &con);
    mjr_readPixels(rgb.data(), depth.data(), vp, &con);
  }
  const double bare = frames / Seconds(t0);
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
  return {bare, harness};
}

}  // namespace

int BenchSimVerb(const BenchSimArgs& a) {
  const scenarios::Scenario scenario = LoadScenarioFile(a.scenario, {});
  const scenes::SceneSpec spec = EpisodeScene(scenario, a.seed);
  const MjcfModel xml = EpisodeMjcf(scenario, spec);
  const std::string xml_dir =
      (std::filesystem::temp_directory_path() / ("seekbench_bench_" + std::to_string(getpid())))
          .string();
  const std::string xml_path = scenes::WriteMjcfFiles(xml, xml_dir, "scene.xml");
  const sim::GlBackend backend = sim::ParseGlBackend(scenario.sim.render_backend);

  const double bare = BareStepsPerSecond(xml_path, spec, a.steps);
  const double harness = HarnessStepsPerSecond(xml, spec, a.steps);
  const auto testspeed = TestspeedStepsPerSecond(xml_path, a.steps);
  std::filesystem::remove_all(xml_dir);
  const RenderRates render = RenderFps(xml, spec, a.frames, scenario.robot.camera.width,
                                       scenario.robot.camera.height, backend);
  std::optional<double> episode_rt, episode_wall, episode_sim;
  EpisodeTimings split;
  if (a.episode) {
    const auto models = LoadAgentModels(a.models);  // or --no-episode
    const auto t0 = Clock::now();
    const EpisodeTrace trace = RunEpisode(scenario, a.seed, "tsp", models);
    episode_wall = Seconds(t0);
    episode_sim =
        trace.queries.empty() ? 0.0 : trace.queries.back().end_s - trace.queries.front().start_s;
    episode_rt = *episode_sim / *episode_wall;
    split = trace.timings;
  }
  std::ostringstream text;
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "physics (%s, %zu objects, %d steps):\n  bare mj_step        %10.0f steps/s\n"
                "  seekbench World     %10.0f steps/s   ratio %.3f (target >= 0.8)\n",
                spec.name.c_str(), spec.objects.size(), a.steps, bare, harness, harness / bare);
  text << buf;
  if (testspeed) {
    std::snprintf(buf, sizeof(buf),
                  "  mujoco-testspeed    %10.0f steps/s (same MJCF, no controls)\n", *testspeed);
    text << buf;
  }
  std::snprintf(buf, sizeof(buf),
                "rendering (head camera %dx%d RGB + depth, %s, %d frames):\n  bare mjr_render     "
                "%10.1f frames/s\n"
                "  seekbench Renderer  %10.1f frames/s  ratio %.3f (target >= 0.9)\n",
                scenario.robot.camera.width, scenario.robot.camera.height,
                sim::GlBackendName(backend), a.frames, render.bare_fps, render.harness_fps,
                render.harness_fps / render.bare_fps);
  text << buf;
  if (episode_rt) {
    std::snprintf(
        buf, sizeof(buf),
        "episode (tsp, seed %lld, %d queries): %.1f s sim in %.1f s wall = %.1fx real time\n",
        a.seed, scenario.queries.count, *episode_sim, *episode_wall, *episode_rt);
    text << buf;
    const double other = *episode_wall - split.stability_check_s - split.physics_s - split.laser_s -
                         split.render_s - split.agent_s;
    std::snprintf(buf, sizeof(buf),
                  "  split: physics %.1f s, lasers %.1f s, rendering %.1f s, agent %.1f s, "
                  "stability check %.1f s, other %.1f s\n"
                  "  excluding rendering: %.1fx real time (target >= 10x)\n",
                  split.physics_s, split.laser_s, split.render_s, split.agent_s,
                  split.stability_check_s, other, *episode_sim / (*episode_wall - split.render_s));
    text << buf;
  }
  Json j;
  j["bench"] = "sim";
  j["scene"] = spec.name;
  j["objects"] = spec.objects.size();
  j["physics"] = {{"bare_steps_per_s", bare},
                  {"harness_steps_per_s", harness},
                  {"ratio", harness / bare},
                  {"testspeed_steps_per_s", JsonOrNull(testspeed)}};
  Json r;
  r["backend"] = sim::GlBackendName(backend);
  r["width"] = scenario.robot.camera.width;
  r["height"] = scenario.robot.camera.height;
  r["bare_fps"] = render.bare_fps;
  r["harness_fps"] = render.harness_fps;
  r["ratio"] = render.harness_fps / render.bare_fps;
  j["render"] = std::move(r);
  if (episode_rt) {
    j["episode"] = {
        {"policy", "tsp"},
        {"sim_s", *episode_sim},
        {"wall_s", *episode_wall},
        {"real_time_factor", *episode_rt},
        {"real_time_factor_without_rendering", *episode_sim / (*episode_wall - split.render_s)},
        {"split_s",
         {{"physics", split.physics_s},
          {"lasers", split.laser_s},
          {"rendering", split.render_s},
          {"agent", split.agent_s},
          {"stability_check", split.stability_check_s}}}};
  } else {
    j["episode"] = nullptr;
  }
  PrintFigures(text.str(), DumpJson(j), a.json, a.json_out);
  return 0;
}

}  // namespace seekbench::eval
