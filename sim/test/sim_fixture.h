#pragma once
// The thesis two-room scene and robot, compiled once per test.

#include <memory>

#include "robots/shelly.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "sim/world.h"

namespace seekbench::sim::testing {

struct SceneFixture {
  scenes::SceneSpec spec;
  robots::ShellyParams robot;
  std::unique_ptr<World> world;

  /// `carriers` as scenes::MjcfOptions::object_carriers (-1: objects are free bodies).
  explicit SceneFixture(std::uint64_t seed = 0, int width = 160, int height = 120,
                        int carriers = -1) {
    Rng rng(seed);
    spec = scenes::Generate(scenes::SceneParams{}, &rng);
    scenes::MjcfOptions opt;
    opt.offscreen_width = width;
    opt.offscreen_height = height;
    opt.object_carriers = carriers;
    world = std::make_unique<World>(scenes::ToMjcf(spec, robot, opt), robot);
    world->SetBasePose(spec.robot_start);
  }
};

}  // namespace seekbench::sim::testing
