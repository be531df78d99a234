#pragma once
/// An episode's home rebuilt for replay: its log, the scenario and seed it ran, and a World
/// (sim) of the same model, into which ApplyReplayState puts each logged instant. Used by
/// `seekbench video` and `seekbench-view`.

#include <memory>
#include <string>
#include <vector>

#include "eval/replay/replay_log.h"
#include "scenarios/scenario.h"
#include "scenes/scene_spec.h"

namespace seekbench::sim {
class World;
}

namespace seekbench::eval {

struct ReplayScene {
  /// Reads `<dir>/episodes/<episode>.replay` and rebuilds its home with an off-screen buffer of
  /// at least width x height. @throws std::invalid_argument for an unknown episode,
  /// std::runtime_error for a bad log.
  ReplayScene(const std::string& dir, const std::string& episode, int width, int height);
  ~ReplayScene();

  ReplayLog log;
  scenarios::Scenario scenario;
  scenes::SceneSpec spec;
  std::unique_ptr<sim::World> world;
};

/// The overlay at sim time `t`: time, policy and seed; the query (or phase); the last event.
std::vector<std::string> OverlayLines(const ReplayLog& log, double t);

}  // namespace seekbench::eval
