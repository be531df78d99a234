// `seekbench bench arm`.

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/json.h"
#include "eval/bench/bench.h"
#include "eval/offline/arm_eval.h"
#include "eval/offline/perception_eval.h"
#include "eval/report/summary_format.h"
#include "scenarios/scenario.h"

namespace seekbench::eval {
namespace {

struct Side {
  int runs{0}, with_contact{0}, contacts{0};
  std::vector<double> error_mm, seconds;
  std::map<std::string, int> parts;  // contacts by "other (arm part)"
};

void Add(Side* side, const std::vector<std::string>& contacts, double error_m, double s) {
  ++side->runs;
  side->with_contact += !contacts.empty();
  side->contacts += static_cast<int>(contacts.size());
  side->error_mm.push_back(1e3 * error_m);
  side->seconds.push_back(s);
  for (const auto& c : contacts) ++side->parts[c];
}

Json SideJson(const Side& s) {
  Json parts = Json::object();
  for (const auto& [c, n] : s.parts) parts[c] = n;
  return {{"runs", s.runs},
          {"runs_with_arm_contact", s.with_contact},
          {"arm_contacts_per_run", s.runs ? static_cast<double>(s.with_contact) / s.runs : 0.0},
          {"distinct_contacts", s.contacts},
          {"gripper_error_mm_median", Quantile(s.error_mm, 0.5)},
          {"seconds_median", Quantile(s.seconds, 0.5)},
          {"contacts", parts}};
}

}  // namespace

int BenchArmVerb(const BenchArmArgs& a) {
  ArmEvalParams p;
  for (const auto& [name, kind] : scenarios::ArmKindNames()) {
    if (a.arm == name) p.arm = kind;
  }
  p.scenes = a.scenes;
  p.seed = a.seed;
  p.clutter = a.clutter;
  p.plan.planner = a.planner;
  p.plan.max_checks = a.max_checks;
  p.camera_width = a.width;
  p.camera_height = a.height;
  const ArmEvaluation e = EvaluateArm(p, Progress("staging"));
  int feasible = 0, planned_ok = 0, direct = 0;
  std::map<std::string, int> infeasible, statuses;
  std::vector<double> ms, path_rad, straight_rad, checks;
  Side planned, straight;
  for (const auto& s : e.samples) {
    if (!s.feasible) {
      ++infeasible[s.infeasible.substr(0,
                                       std::min(s.infeasible.find(" ("), s.infeasible.find(':')))];
      continue;
    }
    ++feasible;
    ++statuses[s.status];
    ms.push_back(s.plan_ms);
    checks.push_back(static_cast<double>(s.checks));
    straight_rad.push_back(s.straight_rad);
    if (s.status == "ok") {
      ++planned_ok;
      direct += s.direct;
      path_rad.push_back(s.path_rad);
      Add(&planned, s.planned_contacts, s.planned_error_m, s.planned_s);
    }
    Add(&straight, s.straight_contacts, s.straight_error_m, s.straight_s);
  }
  const double success = feasible ? static_cast<double>(planned_ok) / feasible : 0.0;
  std::ostringstream text;
  char line[512];
  std::snprintf(
      line, sizeof(line),
      "%d staged tabletops (%d objects of clutter each at most, seed %llu, %s arm): %d feasible\n",
      static_cast<int>(e.samples.size()), a.clutter, a.seed, a.arm.c_str(), feasible);
  text << line;
  for (const auto& [why, n] : infeasible) text << "  infeasible, " << why << ": " << n << "\n";
  std::snprintf(line, sizeof(line),
                "planner %s: success %.3f (%d of %d; %d direct), median %.1f ms (%.0f checks), "
                "path %.2f rad vs %.2f straight through the ready pose\n",
                a.planner.c_str(), success, planned_ok, feasible, direct, Quantile(ms, 0.5),
                Quantile(checks, 0.5), Quantile(path_rad, 0.5), Quantile(straight_rad, 0.5));
  text << line;
  std::snprintf(line, sizeof(line), "%-26s %6s %22s %18s %10s\n", "approach", "runs",
                "runs with arm contact", "gripper error mm", "seconds");
  text << line;
  for (const auto& [name, side] : {std::pair{"planned (OMPL + FCL)", &planned},
                                   std::pair{"straight interpolation", &straight}}) {
    std::snprintf(line, sizeof(line), "%-26s %6d %15d (%.3f) %18.1f %10.1f\n", name, side->runs,
                  side->with_contact,
                  side->runs ? static_cast<double>(side->with_contact) / side->runs : 0.0,
                  Quantile(side->error_mm, 0.5), Quantile(side->seconds, 0.5));
    text << line;
  }
  text << "targets: success >= 0.98 on feasible scenes, median <= 100 ms, arm contacts <= 0.02 "
          "per plan\n";
  Json infeasible_json = Json::object();
  for (const auto& [why, n] : infeasible) infeasible_json[why] = n;
  Json status_json = Json::object();
  for (const auto& [st, n] : statuses) status_json[st] = n;
  Json samples = Json::array();
  for (const auto& s : e.samples) {
    samples.push_back({{"target", s.target},
                       {"feasible", s.feasible},
                       {"infeasible", s.infeasible},
                       {"status", s.status},
                       {"direct", s.direct},
                       {"plan_ms", s.plan_ms},
                       {"waypoints", s.waypoints},
                       {"octree_leaves", s.octree_leaves},
                       {"planned_contacts", s.planned_contacts},
                       {"straight_contacts", s.straight_contacts}});
  }
  Json j = {{"bench", "arm"},
            {"scenes", static_cast<int>(e.samples.size())},
            {"seed", a.seed},
            {"clutter", a.clutter},
            {"planner", a.planner},
            {"arm", a.arm},
            {"feasible", feasible},
            {"infeasible", infeasible_json},
            {"statuses", status_json},
            {"success", success},
            {"direct", direct},
            {"plan_ms_median", Quantile(ms, 0.5)},
            {"checks_median", Quantile(checks, 0.5)},
            {"path_rad_median", Quantile(path_rad, 0.5)},
            {"straight_rad_median", Quantile(straight_rad, 0.5)},
            {"planned", SideJson(planned)},
            {"straight", SideJson(straight)}};
  j["samples"] = samples;
  PrintFigures(text.str(), DumpJson(j), a.json, a.json_out);
  return 0;
}

}  // namespace seekbench::eval
