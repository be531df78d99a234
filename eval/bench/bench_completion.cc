// `seekbench bench completion`.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/json.h"
#include "eval/bench/bench.h"
#include "eval/offline/completion_eval.h"
#include "eval/offline/perception_eval.h"
#include "eval/report/summary_format.h"

namespace seekbench::eval {
namespace {

struct Group {
  int n{0};
  std::vector<double> error_mm, coverage, ms;
  std::map<std::string, int> methods;
};

void Add(Group* g, const CompletionSample& s) {
  ++g->n;
  g->error_mm.push_back(1e3 * s.error_m);
  g->coverage.push_back(s.coverage);
  g->ms.push_back(s.ms);
  ++g->methods[s.method];
}

std::string MostChosen(const Group& g) {
  std::string best;
  int count = -1;
  for (const auto& [m, c] : g.methods) {
    if (c > count) best = m, count = c;
  }
  return best;
}

Json GroupJson(const Group& g) {
  Json methods = Json::object();
  for (const auto& [m, c] : g.methods) methods[m] = c;
  return {{"objects", g.n},
          {"error_mm_median", Quantile(g.error_mm, 0.5)},
          {"coverage_median", Quantile(g.coverage, 0.5)},
          {"ms_median", Quantile(g.ms, 0.5)},
          {"methods", methods}};
}

}  // namespace

int BenchCompletionVerb(const BenchCompletionArgs& a) {
  CompletionEvalParams p;
  p.instances_per_category = a.instances;
  p.views_per_instance = a.views;
  p.seed = a.seed;
  p.camera_width = a.width;
  p.camera_height = a.height;
  std::stringstream list(a.categories);
  for (std::string c; std::getline(list, c, ',');) {
    if (!c.empty()) p.categories.push_back(c);
  }
  const auto progress = Progress("completing");
  const CompletionEvaluation e = EvaluateCompletion(
      p, [&](int done, int total, const std::string&) { progress(done, total); });
  std::map<std::string, Group> by_category;
  Group all, round;  // round: rotational objects 10-20 cm across
  for (const auto& s : e.samples) {
    Add(&by_category[s.category], s);
    Add(&all, s);
    if (s.rotational && s.diameter_m >= 0.10 && s.diameter_m <= 0.20) Add(&round, s);
  }
  std::ostringstream text;
  char line[256];
  std::snprintf(line, sizeof(line), "%-20s %7s  %-22s %10s %9s %8s\n", "category", "objects",
                "method (most chosen)", "error (mm)", "coverage", "ms");
  text << line;
  Json categories = Json::array();
  double worst_mm = 0;
  for (const auto& [name, g] : by_category) {
    std::snprintf(line, sizeof(line), "%-20s %7d  %-22s %10.1f %9.2f %8.1f\n", name.c_str(), g.n,
                  MostChosen(g).c_str(), Quantile(g.error_mm, 0.5), Quantile(g.coverage, 0.5),
                  Quantile(g.ms, 0.5));
    text << line;
    worst_mm = std::max(worst_mm, Quantile(g.error_mm, 0.5));
    Json c = GroupJson(g);
    c["category"] = name;
    categories.push_back(c);
  }
  std::snprintf(line, sizeof(line),
                "all: %d objects of %d views (%d unsegmented), median error %.1f mm, coverage "
                "%.2f, %.1f ms; worst category median %.1f mm\n"
                "round 10-20 cm across: %d objects, median error %.1f mm, %.1f ms\n"
                "targets: round <= 2 mm in <= 50 ms, every category <= 5 mm\n",
                all.n, e.views, e.unsegmented, Quantile(all.error_mm, 0.5),
                Quantile(all.coverage, 0.5), Quantile(all.ms, 0.5), worst_mm, round.n,
                Quantile(round.error_mm, 0.5), Quantile(round.ms, 0.5));
  text << line;
  Json j = {{"bench", "completion"},
            {"views", e.views},
            {"unsegmented", e.unsegmented},
            {"all", GroupJson(all)},
            {"round_10_20cm", GroupJson(round)},
            {"worst_category_error_mm_median", worst_mm},
            {"categories", categories}};
  PrintFigures(text.str(), DumpJson(j), a.json, a.json_out);
  return 0;
}

}  // namespace seekbench::eval
