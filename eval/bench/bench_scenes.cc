// `seekbench bench scenes`: generating and compiling a procedural home, and physics with its
// resting objects against the same home without them (side by side, same process).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/json.h"
#include "eval/bench/bench.h"
#include "eval/report/summary_format.h"
#include "robots/shelly.h"
#include "scenarios/scenario.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double StepsPerSecond(const MjcfModel& xml, const scenes::SceneSpec& spec, int steps,
                      double sleep_radius_m, int* asleep = nullptr) {
  const robots::ShellyParams robot;
  sim::World world(xml, robot);
  world.SetBasePose(spec.robot_start);
  if (world.Settle(0.5) != sim::StepStatus::kOk)
    throw std::runtime_error("bench: " + world.diverged_reason());
  world.SetSleepRadius(sleep_radius_m);
  if (asleep) *asleep = world.sleeping();
  const auto t0 = Clock::now();
  if (world.Step(steps) != sim::StepStatus::kOk)
    throw std::runtime_error("bench: " + world.diverged_reason());
  return steps / Since(t0);
}

}  // namespace

int BenchScenesVerb(const BenchScenesArgs& a) {
  scenes::SceneParams p;
  p.generator = "procedural";
  p.rooms = a.rooms;
  p.objects_per_table = 5;
  p.unique_categories = false;
  // Enough tables for the object count asked for at four a table (five are tried, as not
  // every table fits five); objects beyond the count are dropped.
  const int tables = (a.objects + 3) / 4;
  p.min_tables_per_room = std::min(6, std::max(1, tables / a.rooms));
  p.max_tables_per_room = std::min(6, p.min_tables_per_room + 1);
  Rng rng(static_cast<std::uint64_t>(a.seed));
  auto t0 = Clock::now();
  scenes::SceneSpec spec = scenes::Generate(p, &rng);
  if (static_cast<int>(spec.objects.size()) > a.objects) spec.objects.resize(a.objects);
  const double generate_s = Since(t0);
  const robots::ShellyParams robot;
  scenes::MjcfOptions kinematic;
  kinematic.object_carriers = scenarios::SimConfig{}.max_simulated_objects;
  t0 = Clock::now();
  const MjcfModel xml = scenes::ToMjcf(spec, robot, kinematic);
  { sim::World compiled(xml, robot); }
  const double compile_s = Since(t0);
  // Side by side, same home: no objects; every object a free body; objects resting
  // kinematically with carriers for those near the robot (what episodes run).
  scenes::SceneSpec empty = spec;
  empty.objects.clear();
  // Three interleaved rounds, medians reported: the two rates that make the ratio see the
  // same machine load. Free bodies are slow; one round of a fifth of the steps.
  const MjcfModel empty_xml = scenes::ToMjcf(empty, robot, {});
  std::vector<double> without_runs, resting_runs;
  int asleep = 0;
  for (int round = 0; round < 3; ++round) {
    without_runs.push_back(StepsPerSecond(empty_xml, empty, a.steps, 0.0));
    resting_runs.push_back(StepsPerSecond(xml, spec, a.steps, a.sleep_radius_m, &asleep));
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double without = median(without_runs), sleeping = median(resting_runs);
  const double with =
      StepsPerSecond(scenes::ToMjcf(spec, robot, {}), spec, std::max(500, a.steps / 5), 0.0);
  char buf[1024];
  std::snprintf(buf, sizeof(buf),
                "home: %d rooms, %zu tables, %zu other furniture, %zu objects (seed %lld)\n"
                "  generate (with validation) %7.3f s\n  MJCF + compile            %7.3f s\n"
                "  total                      %7.3f s (target < 1 s)\n"
                "physics (%d steps, median of 3 interleaved rounds), steps/s:\n"
                "  without objects            %8.0f\n"
                "  objects as free bodies     %8.0f  ratio %.3f\n"
                "  objects resting (carriers) %8.0f  ratio %.3f (target >= 0.5; %d of %zu resting, "
                "clearance %.2f m)\n",
                a.rooms, spec.tables.size(), spec.furniture.size(), spec.objects.size(), a.seed,
                generate_s, compile_s, generate_s + compile_s, a.steps, without, with,
                with / without, sleeping, sleeping / without, asleep, spec.objects.size(),
                a.sleep_radius_m);
  Json j;
  j["bench"] = "scenes";
  j["rooms"] = a.rooms;
  j["tables"] = spec.tables.size();
  j["objects"] = spec.objects.size();
  j["generate_s"] = generate_s;
  j["compile_s"] = compile_s;
  j["total_s"] = generate_s + compile_s;
  j["steps_per_s_without_objects"] = without;
  j["steps_per_s_free_objects"] = with;
  j["steps_per_s_resting_objects"] = sleeping;
  j["ratio_free"] = with / without;
  j["ratio"] = sleeping / without;
  j["resting"] = asleep;
  PrintFigures(buf, DumpJson(j), a.json, a.json_out);
  return 0;
}

}  // namespace seekbench::eval
