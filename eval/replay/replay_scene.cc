#include "eval/replay/replay_scene.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "eval/episode/episode.h"
#include "eval/episode/load.h"
#include "robots/shelly.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace fs = std::filesystem;

ReplayScene::ReplayScene(const std::string& dir, const std::string& episode, int width,
                         int height) {
  const std::string path = dir + "/episodes/" + episode + ".replay";
  if (!fs::is_regular_file(path)) {
    throw std::invalid_argument("no episode '" + episode + "' in " + dir + " (no " + path +
                                "; episode ids are <variant>/<policy>_seed<N>, as in report.md)");
  }
  log = ReadReplayLog(path);
  // The home again, from the scenario and seed the episode ran.
  const std::string yaml = fs::temp_directory_path().string() + "/seekbench_replay_" +
                           std::to_string(getpid()) + ".yaml";
  std::ofstream(yaml) << log.scenario_yaml;
  scenario = LoadScenarioFile(yaml, {});
  fs::remove(yaml);
  // The renderer's buffer must hold the pictures as well as the robot's camera.
  scenario.robot.camera.width = std::max(scenario.robot.camera.width, width);
  scenario.robot.camera.height = std::max(scenario.robot.camera.height, height);
  spec = EpisodeScene(scenario, log.seed);
  world = std::make_unique<sim::World>(EpisodeMjcf(scenario, spec), RobotFor(scenario));
}

ReplayScene::~ReplayScene() = default;

std::vector<std::string> OverlayLines(const ReplayLog& log, double t) {
  char line[256];
  std::vector<std::string> lines;
  std::snprintf(line, sizeof(line), "t = %.1f s   policy %s   seed %lld", t, log.policy.c_str(),
                log.seed);
  lines.push_back(line);
  const int q = log.QueryAt(t);
  if (q >= 0) {
    const auto& query = log.queries[q];
    // The outcome shows once the query has ended, not before.
    const bool ended = t + 1.0 / log.rate_hz >= query.end_s;
    std::snprintf(line, sizeof(line), "query %d/%zu: \"%s\" (%s)%s%s", q + 1, log.queries.size(),
                  query.request.c_str(), query.category.c_str(), ended ? " -> " : "",
                  ended ? query.outcome.c_str() : "");
  } else if (t >= log.passive_start_s && t < log.passive_end_s) {
    std::snprintf(line, sizeof(line), "passive learning phase");
  } else {
    std::snprintf(line, sizeof(line), "between queries");
  }
  lines.push_back(line);
  if (const ReplayEvent* e = log.EventAt(t)) {
    std::string detail = e->detail.substr(0, 70);
    std::snprintf(line, sizeof(line), "%s%s%s", e->type.c_str(), detail.empty() ? "" : ": ",
                  detail.c_str());
    lines.push_back(line);
  }
  return lines;
}

}  // namespace seekbench::eval
