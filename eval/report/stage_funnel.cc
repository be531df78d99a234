#include "eval/report/stage_funnel.h"

#include <algorithm>
#include <cstdio>

#include "eval/report/markdown.h"
#include "eval/report/plots.h"
#include "eval/stats/stats.h"

namespace seekbench::eval {
namespace {

std::string Fmt(double v, const char* f = "%.2f") {
  char buf[32];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

// "k/n = 0.40 [0.25, 0.57]" (95% Wilson).
std::string Share(int k, int n) {
  if (n == 0) return "-";
  const Interval ci = WilsonInterval(k, n);
  return std::to_string(k) + "/" + std::to_string(n) + " = " + Fmt(static_cast<double>(k) / n) +
         " [" + Fmt(ci.lo) + ", " + Fmt(ci.hi) + "]";
}

Bar ShareBar(const std::string& label, int k, int n) {
  const Interval ci = WilsonInterval(k, n);
  return {label, n ? static_cast<double>(k) / n : 0.0, ci.lo, ci.hi};
}

}  // namespace

StageFunnel FunnelOf(const std::vector<ResultRow>& rows, const std::string& policy) {
  StageFunnel f;
  for (const auto& r : rows) {
    if (r.policy != policy) continue;
    ++f.queries;
    f.found += r.found_s.has_value();
    f.picked += r.picked_s.has_value();
    f.carried += r.carried_s.has_value();
    f.delivered += r.delivered_s.has_value();
    f.grasp_attempts += r.grasp_attempts;
    f.drops += r.drops;
    f.arm_collisions += r.arm_collisions;
    if (r.delivered_s) f.delivered_s.push_back(*r.delivered_s);
  }
  return f;
}

void WriteStageFunnels(std::ostream& os, const std::string& out_dir, const scenarios::Suite& suite,
                       const std::vector<ResultRow>& rows) {
  bool header = false;
  for (const auto& v : suite.variants) {
    if (v.scenario.queries.task != scenarios::Task::kDeliver) continue;
    std::vector<ResultRow> of;
    for (const auto& r : rows) {
      if (r.variant == v.id) of.push_back(r);
    }
    if (of.empty()) continue;
    if (!header) {
      os << "## Delivery stages\n\n"
            "Each query of a delivery as the judge saw it in the world: *found* (the target "
            "reported within the found tolerance of where it stood), *picked* (lifted 5 cm and "
            "held by the hand for 2 s), *carried* (brought over the person's palms in the hand, "
            "no drop since the pick), *delivered* (the target rests in the person's palms once "
            "the hand has gone). Shares "
            "of all queries with 95% Wilson intervals; *picked of found* is the grasp's own "
            "rate; attempts are arm grasps that closed the fingers, drops the target out of "
            "the hand after a pick, arm contacts those begun between the arm and anything but "
            "the target.\n\n";
      header = true;
    }
    os << "### " << v.id << "\n\n"
       << "| policy | found | picked | carried | delivered | picked of found | grasp attempts | "
          "drops | arm contacts per query | median s to delivered |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    std::vector<std::pair<std::string, std::vector<Bar>>> series;
    for (const auto& policy : v.scenario.policies) {
      const StageFunnel f = FunnelOf(of, policy);
      if (f.queries == 0) continue;
      const int n = f.queries;
      os << "| " << MarkdownText(policy) << " | " << Share(f.found, n) << " | "
         << Share(f.picked, n) << " | " << Share(f.carried, n) << " | " << Share(f.delivered, n)
         << " | " << Share(f.picked, f.found) << " | " << f.grasp_attempts << " | " << f.drops
         << " | " << Fmt(static_cast<double>(f.arm_collisions) / n, "%.3f") << " | "
         << (f.delivered_s.empty() ? std::string("-") : Fmt(Median(f.delivered_s), "%.1f"))
         << " |\n";
      series.push_back(
          {policy,
           {ShareBar("found", f.found, n), ShareBar("picked", f.picked, n),
            ShareBar("carried", f.carried, n), ShareBar("delivered", f.delivered, n)}});
    }
    os << "\n";
    const std::string png = "plots/stages_" + v.id + ".png";
    std::string why;
    if (PlotGroupedBars({"found", "picked", "carried", "delivered"}, series,
                        "Delivery stages: " + v.id + " (share of queries, 95% Wilson)",
                        "share of queries", out_dir + "/" + png, &why)) {
      os << "![delivery stages of " << v.id << "](" << png << ")\n\n";
    } else {
      os << "(no plot: " << why << ")\n\n";
    }
  }
}

}  // namespace seekbench::eval
