// `seekbench bench scenes`: generating and compiling a procedural home, and physics with its
// resting objects against the same home without them (side by side, same process).

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "eval/verbs.h"
#include "robots/shelly.h"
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
  p.objects_per_table = 4;
  p.unique_categories = false;
  // Enough tables for the object count asked for (4 objects a table, when they fit).
  const int tables = (a.objects + 3) / 4;
  p.min_tables_per_room = std::min(6, std::max(1, tables / a.rooms));
  p.max_tables_per_room = std::min(6, p.min_tables_per_room + 1);
  Rng rng(static_cast<std::uint64_t>(a.seed));
  auto t0 = Clock::now();
  scenes::SceneSpec spec = scenes::Generate(p, &rng);
  const double generate_s = Since(t0);
  const robots::ShellyParams robot;
  t0 = Clock::now();
  const MjcfModel xml = scenes::ToMjcf(spec, robot, {});
  { sim::World compiled(xml, robot); }
  const double compile_s = Since(t0);
  const double with = StepsPerSecond(xml, spec, a.steps, 0.0);
  int asleep = 0;
  const double sleeping = StepsPerSecond(xml, spec, a.steps, a.sleep_radius_m, &asleep);
  scenes::SceneSpec empty = spec;
  empty.objects.clear();
  const double without = StepsPerSecond(scenes::ToMjcf(empty, robot, {}), empty, a.steps, 0.0);
  char buf[1024];
  std::snprintf(buf, sizeof(buf),
                "home: %d rooms, %zu tables, %zu other furniture, %zu objects (seed %lld)\n"
                "  generate (with validation) %7.3f s\n  MJCF + compile            %7.3f s\n"
                "  total                      %7.3f s (target < 1 s)\n"
                "physics (%d steps), steps/s:\n  without objects            %8.0f\n"
                "  with objects, all awake    %8.0f  ratio %.3f\n"
                "  with objects, sleeping     %8.0f  ratio %.3f (target >= 0.5; %d of %zu asleep, "
                "radius %.1f m)\n",
                a.rooms, spec.tables.size(), spec.furniture.size(), spec.objects.size(), a.seed,
                generate_s, compile_s, generate_s + compile_s, a.steps, without, with,
                with / without, sleeping, sleeping / without, asleep, spec.objects.size(),
                a.sleep_radius_m);
  std::ostringstream json;
  json << "{\"bench\": \"scenes\", \"rooms\": " << a.rooms << ", \"tables\": " << spec.tables.size()
       << ", \"objects\": " << spec.objects.size() << ", \"generate_s\": " << generate_s
       << ", \"compile_s\": " << compile_s << ", \"total_s\": " << generate_s + compile_s
       << ", \"steps_per_s_without_objects\": " << without
       << ", \"steps_per_s_with_objects\": " << with
       << ", \"steps_per_s_with_sleeping_objects\": " << sleeping
       << ", \"ratio_awake\": " << with / without << ", \"ratio\": " << sleeping / without
       << ", \"asleep\": " << asleep << "}";
  if (!a.json_out.empty()) std::ofstream(a.json_out) << json.str() << "\n";
  if (a.json) {
    std::cout << json.str() << std::endl;
    std::cerr << buf;
  } else {
    std::cout << buf;
  }
  return 0;
}

}  // namespace seekbench::eval
