// `seekbench bench planner`: the agent's grid A* against OMPL (RRT-Connect in SE(2) and its
// path simplifier) on the same inflated occupancy grids of a scenario's homes, between the
// same seeded pairs of free poses: success, time per plan and path length.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/json.h"
#include "core/rng.h"
#include "eval/bench/bench.h"
#include "eval/episode/episode.h"
#include "eval/episode/load.h"
#include "eval/episode/scene_to_map.h"
#include "eval/report/summary_format.h"
#include "planning/ompl_planner.h"
#include "planning/path_planner.h"
#include "robots/shelly.h"

namespace seekbench::eval {
namespace {

using Clock = std::chrono::steady_clock;

struct Tally {
  int solved{0};
  std::vector<double> ms;
  double length_m{0};     // summed over pairs both planners solved
  double clearance_m{0};  // the path's least clearance from the map, summed likewise
};

// The least distance from the prior map's obstacles along a path (every half cell).
double LeastClearance(const planning::OccupancyGrid& grid,
                      const std::vector<Eigen::Vector2d>& path) {
  double least = 1e9;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double len = (path[i + 1] - path[i]).norm();
    const int n = std::max(1, static_cast<int>(len / (0.5 * grid.resolution())));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / n);
      least = std::min(least, grid.Clearance(grid.ToCell(p)));
    }
  }
  return least;
}

}  // namespace

int BenchPlannerVerb(const BenchPlannerArgs& a) {
  const scenarios::Scenario scenario = LoadScenarioFile(a.scenario, {});
  const scenarios::SeedRange seeds = scenarios::ParseSeedRange(a.seeds, "--seeds");
  const robots::ShellyParams robot;
  planning::GridParams gp;
  gp.robot_radius_m = robot.base_radius_m;
  Tally astar, ompl;
  int pairs = 0, both = 0;
  const bool tty = isatty(fileno(stderr));
  for (long long seed = seeds.first; seed <= seeds.last; ++seed) {
    const scenes::SceneSpec spec = EpisodeScene(scenario, seed);
    const planning::OccupancyGrid grid(PriorMapFromScene(spec), gp);
    Rng rng = Rng(static_cast<std::uint64_t>(seed)).Child("bench_planner");
    const auto free_pose = [&] {
      for (;;) {
        const Eigen::Vector2d p(rng.Uniform(spec.footprint.x0_m, spec.footprint.x1_m),
                                rng.Uniform(spec.footprint.y0_m, spec.footprint.y1_m));
        if (grid.Comfortable(grid.ToCell(p))) return p;
      }
    };
    for (int k = 0; k < a.pairs; ++k) {
      const Eigen::Vector2d s = free_pose();
      Eigen::Vector2d g = free_pose();
      while ((g - s).norm() < a.min_distance_m) g = free_pose();
      ++pairs;
      auto t0 = Clock::now();
      const planning::PlanResult ra = planning::PlanPath(grid, s, g, {});
      astar.ms.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
      planning::OmplPlanParams op;
      op.time_limit_s = a.ompl_time_s;
      op.seed = static_cast<std::uint32_t>(1000 * seed + k + 1);
      t0 = Clock::now();
      const planning::PlanResult ro = planning::PlanPathOmpl(grid, s, g, op);
      ompl.ms.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
      const bool a_ok = ra.status == planning::PlanStatus::kOk;
      const bool o_ok = ro.status == planning::PlanStatus::kOk;
      astar.solved += a_ok;
      ompl.solved += o_ok;
      if (a_ok && o_ok) {
        astar.length_m += ra.length_m;
        ompl.length_m += ro.length_m;
        astar.clearance_m += LeastClearance(grid, ra.waypoints);
        ompl.clearance_m += LeastClearance(grid, ro.waypoints);
        ++both;
      }
    }
    const int done = static_cast<int>(seed - seeds.first + 1);
    if (tty) {
      std::fprintf(stderr, "\r[%d/%d homes] %d pairs", done, seeds.count(), pairs);
    } else {
      std::fprintf(stderr, "[%d/%d] seed %lld: %d pairs\n", done, seeds.count(), seed, a.pairs);
    }
  }
  if (tty) std::fprintf(stderr, "\n");
  const double ma = astar.ms.empty() ? 0.0 : Median(astar.ms);
  const double mo = ompl.ms.empty() ? 0.0 : Median(ompl.ms);
  char buf[1024];
  std::snprintf(buf, sizeof(buf),
                "planner bench (%s, seeds %s, %d pairs >= %.1f m apart, one core):\n"
                "  grid A*             solved %d/%d  median %7.2f ms  path %.2f m  least clearance "
                "%.3f m\n"
                "  OMPL RRT-Connect    solved %d/%d  median %7.2f ms  path %.2f m  least clearance "
                "%.3f m (SE(2), simplified, %.1f s limit)\n"
                "  A* is %.1fx faster; OMPL's paths are %.3fx as long (pairs both solved; least "
                "clearance: mean over them, the robot's radius is %.2f m)\n",
                scenario.name.c_str(), a.seeds.c_str(), pairs, a.min_distance_m, astar.solved,
                pairs, ma, astar.length_m, both ? astar.clearance_m / both : 0.0, ompl.solved,
                pairs, mo, ompl.length_m, both ? ompl.clearance_m / both : 0.0, a.ompl_time_s,
                ma > 0 ? mo / ma : 0.0, astar.length_m > 0 ? ompl.length_m / astar.length_m : 0.0,
                robot.base_radius_m);
  Json j;
  j["bench"] = "planner";
  j["scenario"] = scenario.name;
  j["pairs"] = pairs;
  j["astar_solved"] = astar.solved;
  j["ompl_solved"] = ompl.solved;
  j["astar_median_ms"] = ma;
  j["ompl_median_ms"] = mo;
  j["astar_length_m"] = astar.length_m;
  j["ompl_length_m"] = ompl.length_m;
  j["astar_least_clearance_m"] = both ? astar.clearance_m / both : 0.0;
  j["ompl_least_clearance_m"] = both ? ompl.clearance_m / both : 0.0;
  j["speed_ratio"] = ma > 0 ? mo / ma : 0.0;
  j["length_ratio"] = astar.length_m > 0 ? ompl.length_m / astar.length_m : 0.0;
  PrintFigures(buf, DumpJson(j), a.json, a.json_out);
  return 0;
}

}  // namespace seekbench::eval
