#include "eval/report.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "eval/suite_runner.h"
#include "eval/summary_format.h"

namespace seekbench::eval {
namespace {

struct ThesisFigure {
  double p_first;
  double time_s;
};

// Thesis ch. 9 (summarized in ch. 1.3.4): random, TSP and the PLSA oracle.
const std::map<std::string, ThesisFigure>& Ch9Figures() {
  static const std::map<std::string, ThesisFigure> kFigures = {
      {"random", {0.36, 82.68}}, {"tsp", {0.35, 61.0}}, {"plsa", {0.90, 26.13}}};
  return kFigures;
}

std::string Fmt(double v, const char* f = "%.2f") {
  char buf[32];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

}  // namespace

void WriteReport(const std::string& out_dir, const scenarios::Scenario& scenario,
                 const std::vector<PolicySummary>& summaries, const std::vector<ResultRow>& rows) {
  const std::string path = out_dir + "/report.md";
  std::ofstream os(path + ".tmp");
  os << "# seekbench report: " << scenario.name << "\n\n"
     << "- scenario file: `" << scenario.source_file << "` (resolved: `scenario.resolved.yaml`)\n"
     << "- seeds " << scenario.seeds.first << ".." << scenario.seeds.last << ", "
     << scenario.queries.count << " queries per episode, policies: ";
  for (std::size_t i = 0; i < scenario.policies.size(); ++i)
    os << (i ? ", " : "") << scenario.policies[i];
  os << "\n- code version `" << CodeVersion() << "`, results in `results.sqlite`\n"
     << "- time to container is sim time"
     << (scenario.metrics_exclude_inspection_time ? ", table inspection excluded (as in the thesis)"
                                                  : "")
     << "; intervals are 95% Wilson intervals\n\n";
  os << "## Summary\n\n" << SummaryMarkdown(summaries) << "\n";
  bool privileged = false;
  for (const auto& r : rows) privileged = privileged || !r.privileges.empty();
  if (privileged) {
    os << "Rows of `ground_truth` use the privileged `ground_truth_container` oracle: an upper "
          "bound, "
          "not a policy a robot could run.\n\n";
  }
  if (scenario.scene.generator == "thesis_two_rooms") {
    os << "## Beside the thesis (ch. 9)\n\n"
       << "The thesis ran a real robot (wall-clock seconds); we run sim time. Its informed policy "
          "is "
          "the PLSA oracle, which later issues add.\n\n"
       << "| policy | P(first correct), thesis | P(first correct), here | time to container (s), "
          "thesis | "
          "time to container (s), here |\n|---|---|---|---|---|\n";
    for (const auto& [name, fig] : Ch9Figures()) {
      const PolicySummary* ours = nullptr;
      for (const auto& s : summaries) {
        if (s.policy == name) ours = &s;
      }
      os << "| " << name << " | " << Fmt(fig.p_first) << " | "
         << (ours && ours->episodes ? Fmt(ours->p_first_correct) : "-") << " | " << Fmt(fig.time_s)
         << " | "
         << (ours && ours->mean_time_to_container_s ? Fmt(*ours->mean_time_to_container_s, "%.1f")
                                                    : "-")
         << " |\n";
    }
    os << "\n";
  }
  std::map<std::string, std::map<std::string, int>> reasons;
  for (const auto& r : rows) {
    if (r.status != "success") ++reasons[r.policy][r.failure_reason];
  }
  os << "## Failures\n\n";
  if (reasons.empty()) os << "None.\n\n";
  for (const auto& [policy, counts] : reasons) {
    os << "- **" << policy << "**:";
    for (const auto& [reason, n] : counts) os << " " << reason << " x" << n << ";";
    os << "\n";
  }
  os << "\n## Episodes\n\nTop-down maps: the robot's true path per query (one colour each), the "
        "target as a star, numbers at the approach points in visiting order.\n\n";
  std::map<std::pair<std::string, long long>, std::pair<int, int>> episodes;
  for (const auto& r : rows) {
    auto& e = episodes[{r.policy, r.seed}];
    e.first += r.status == "success";
    ++e.second;
  }
  for (const auto& [key, counts] : episodes) {
    const std::string name = key.first + "_seed" + std::to_string(key.second);
    os << "- " << name << ": " << counts.first << "/" << counts.second << " found — ";
    if (std::filesystem::exists(out_dir + "/episodes/" + name + ".png")) {
      os << "![" << name << "](episodes/" << name << ".png)\n";
    } else {
      os << "(no picture)\n";
    }
  }
  os.close();
  if (!os) throw std::runtime_error("cannot write " + path);
  std::filesystem::rename(path + ".tmp", path);
}

}  // namespace seekbench::eval
