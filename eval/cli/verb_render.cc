#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "eval/cli/verbs.h"
#include "eval/episode/episode.h"
#include "eval/episode/load.h"
#include "eval/episode/models.h"
#include "robots/shelly.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "sim/renderer.h"
#include "sim/video.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace {

int CameraIdOrThrow(const sim::World& world, const std::string& camera) {
  const std::string name = camera == "head" ? robots::ShellyNames::kCamera : camera;
  const int id = world.CameraId(name);
  if (id < 0) throw std::runtime_error("model has no camera '" + name + "'");
  return id;
}

}  // namespace

int RenderVerb(const RenderArgs& a) {
  scenarios::Scenario scenario = LoadScenarioFile(a.scenario, a.overrides);
  // The renderer's buffer must hold this picture as well as the robot's camera.
  scenario.robot.camera.width = std::max(scenario.robot.camera.width, a.width);
  scenario.robot.camera.height = std::max(scenario.robot.camera.height, a.height);
  const sim::GlBackend backend =
      sim::ParseGlBackend(a.backend.empty() ? scenario.sim.render_backend : a.backend);
  if (a.out.empty() && a.video.empty())
    throw std::invalid_argument("render: give --out FILE.png or --video FILE.mp4");

  if (!a.out.empty()) {
    const scenes::SceneSpec spec = EpisodeScene(scenario, a.seed);
    const robots::ShellyParams robot = RobotFor(scenario);
    sim::World world(EpisodeMjcf(scenario, spec), robot);
    world.SetBasePose(spec.robot_start);
    Command cmd;
    cmd.head_tilt_rad = 0.35;
    cmd.arm_rad = robots::ArmFoldVector(robot);
    world.ApplyCommand(cmd);
    if (world.Step(static_cast<int>(
            std::lround(std::max(0.5, scenario.sim.settle_s) / scenario.sim.timestep_s))) !=
        sim::StepStatus::kOk) {
      throw std::runtime_error("scene diverged while settling: " + world.diverged_reason());
    }
    sim::Renderer renderer(world.model(), backend, a.width, a.height);
    sim::RenderedFrame frame;
    renderer.Render(world.data(), CameraIdOrThrow(world, a.camera),
                    sim::RenderRequest{true, false, false}, &frame);
    sim::WritePng(a.out, frame.rgb);
    std::cerr << "seekbench: wrote " << a.out << " (" << a.camera << " camera, " << a.width << "x"
              << a.height << ", " << sim::GlBackendName(backend) << ")\n";
  }
  if (!a.video.empty()) {
    const auto models = LoadAgentModels(a.models);
    scenario.sim.render_backend = sim::GlBackendName(backend);
    std::unique_ptr<sim::Renderer> renderer;
    sim::VideoWriter video(a.video, a.fps, a.width, a.height);
    double next_frame_s = -1.0;
    sim::RenderedFrame frame;
    EpisodeHooks hooks;
    hooks.max_sim_s = a.seconds;
    hooks.on_tick = [&](const sim::World& world, double t) {
      if (!renderer)
        renderer = std::make_unique<sim::Renderer>(world.model(), backend, a.width, a.height);
      if (next_frame_s < 0) next_frame_s = t;
      while (t + 1e-9 >= next_frame_s) {
        renderer->Render(world.data(), CameraIdOrThrow(world, a.camera),
                         sim::RenderRequest{true, false, false}, &frame);
        video.Add(frame.rgb);
        next_frame_s += 1.0 / a.fps;
      }
    };
    const EpisodeTrace trace = RunEpisode(scenario, a.seed, a.policy, models, hooks);
    const int frames = video.frames();
    video.Close();
    std::cerr << "seekbench: wrote " << a.video << " (" << frames << " frames at " << a.fps
              << " fps, " << a.camera << " camera, policy " << a.policy << ")\n";
    if (!trace.failure_reason.empty())
      std::cerr << "seekbench: episode ended early: " << trace.failure_reason << "\n";
  }
  return 0;
}

}  // namespace seekbench::eval
