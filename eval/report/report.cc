#include "eval/report/report.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <tuple>

#include "core/atomic_file.h"
#include "core/code_version.h"
#include "eval/report/buffer_curve.h"
#include "eval/report/markdown.h"
#include "eval/report/outcomes.h"
#include "eval/report/plots.h"
#include "eval/report/report_html.h"
#include "eval/report/stage_funnel.h"
#include "eval/report/summary_format.h"
#include "eval/stats/paired.h"
#include "eval/store/episode_id.h"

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

const PolicySummary* Find(const std::vector<PolicySummary>& summaries, const std::string& name) {
  for (const auto& s : summaries) {
    if (s.policy == name && s.episodes > 0) return &s;
  }
  return nullptr;
}

std::string WithInterval(const PolicySummary* s) {
  if (!s) return "-";
  return Fmt(s->p_first_correct) + " [" + Fmt(s->p_first_correct_ci95.lo) + ", " +
         Fmt(s->p_first_correct_ci95.hi) + "] (n = " + std::to_string(s->episodes) + ")";
}

// Thesis ch. 4 Tables 1-2: success = the first-ranked table holds the object.
void WriteCh4(std::ostream& os, const std::string& h, const scenarios::Scenario& scenario,
              const std::vector<PolicySummary>& summaries) {
  const bool ca = scenario.agent.inspect.use_attention;
  os << h << " Beside the thesis (ch. 4, Tables 1 and 2)\n\n"
     << "Success is the share of queries whose first-ranked table held the object. The thesis "
        "queried 20 objects once on a real robot with ImageNet CNNs; we query "
     << scenario.queries.count << " objects per seed with the project's recognizer, "
     << (ca ? "with cognitive attention (the image cropped to the table)"
            : "without cognitive attention (the full image)")
     << "; requests worded `" << EnumName(scenario.queries.wording, scenarios::WordingNames())
     << "`.\n\n"
     << "| method | thesis | here, P(first correct) [95% CI] |\n|---|---|---|\n"
     << "| PLSA with semantic processing (`plsa`) | " << (ca ? "0.75 (Table 2)" : "-") << " | "
     << WithInterval(Find(summaries, "plsa")) << " |\n"
     << "| PLSA, direct match (`plsa_direct`) | "
     << (ca ? "0.65 (Table 2; Table 1 with CA)" : "0.40 (Table 1, full image)") << " | "
     << WithInterval(Find(summaries, "plsa_direct")) << " |\n"
     << "| random table (`random`) | 0.20 (1 in 5) | " << WithInterval(Find(summaries, "random"))
     << " |\n\n";
  if (ca) {
    os << "The full-image ablation (Table 1): run the same file with "
          "`perception.attention=false` into another `--out`.\n\n";
  }
}

// Fig. 9: SS vs pictures in the buffer, for table A, averaged over the seeds.
void WriteBufferSection(std::ostream& os, const std::string& h, const std::string& out_dir,
                        const scenarios::SuiteVariant& variant) {
  const scenarios::Scenario& scenario = variant.scenario;
  std::vector<std::string> csvs;
  const std::string policy = scenario.policies.front();  // the passive phase is the same for all
  for (long long seed = scenario.seeds.first; seed <= scenario.seeds.last; ++seed) {
    const std::string p =
        out_dir + "/episodes/" + EpisodeId(variant.id, policy, seed) + ".buffer.csv";
    if (std::filesystem::exists(p)) csvs.push_back(p);
  }
  if (csvs.empty()) return;
  const std::string table = "A";
  const auto curve = MeanBufferCurve(csvs, table);
  if (curve.empty()) return;
  const std::string png = "buffer_curve_" + variant.id + ".png";
  os << h << " The PLSA's buffer (ch. 4 Fig. 9)\n\n"
     << "Semantic similarity between object labels and table " << table
     << "'s semantic vector as its pictures from the passive phase are added to the buffer, "
        "for the objects on the table and those on other tables; mean over "
     << csvs.size()
     << " seeds (`episodes/*.buffer.csv`). The thesis: similarity of present "
        "objects rises or stabilizes, of absent ones falls; little changes beyond 20 pictures "
        "(hence its buffer of 30).\n\n";
  std::string why;
  if (PlotBufferCurve(
          curve,
          variant.id + ": table " + table + ", mean over " + std::to_string(csvs.size()) + " seeds",
          out_dir + "/" + png, &why)) {
    os << "![buffer curve](" << png << ")\n\n";
  } else {
    os << "(no plot: " << why << ")\n\n";
  }
  os << "| pictures | on the table | on other tables | seeds |\n|---|---|---|---|\n";
  for (const auto& p : curve) {
    if (p.images == 1 || p.images % 5 == 0 || &p == &curve.back()) {
      os << "| " << p.images << " | " << Fmt(p.present, "%.3f") << " | " << Fmt(p.absent, "%.3f")
         << " | " << p.episodes << " |\n";
    }
  }
  os << "\n";
}

// Thesis ch. 9: P(first correct) and time to the right table.
void WriteCh9(std::ostream& os, const std::string& h, const std::string& out_dir,
              const std::string& variant, const scenarios::Scenario& scenario,
              const std::vector<PolicySummary>& summaries) {
  os << h << " Beside the thesis (ch. 9)\n\n"
     << "The thesis ran a real robot (wall-clock seconds); we run sim time. Its informed policy "
        "(the \"oracle\") is the PLSA: `plsa` here, after a passive phase of "
     << scenario.passive_learning.wander_s
     << " s. `expected_time` goes beyond the thesis; `ground_truth` is the privileged bound.\n\n"
     << "| policy | P(first correct), thesis | P(first correct), here [95% CI] | time to "
        "container (s), thesis | time to container (s), here |\n|---|---|---|---|---|\n";
  for (const char* name : {"random", "tsp", "plsa", "expected_time", "ground_truth"}) {
    const auto fig = Ch9Figures().find(name);
    const PolicySummary* ours = Find(summaries, name);
    if (fig == Ch9Figures().end() && !ours) continue;
    const bool thesis = fig != Ch9Figures().end();
    os << "| " << name << " | " << (thesis ? Fmt(fig->second.p_first) : "-") << " | "
       << WithInterval(ours) << " | " << (thesis ? Fmt(fig->second.time_s) : "-") << " | "
       << (ours && ours->mean_time_to_container_s
               ? Fmt(*ours->mean_time_to_container_s, "%.1f") + " [" +
                     Fmt(ours->mean_time_to_container_ci95->lo, "%.1f") + ", " +
                     Fmt(ours->mean_time_to_container_ci95->hi, "%.1f") + "]"
               : "-")
       << " |\n";
  }
  os << "Times are means over the queries that reached the right table, with 95% bootstrap "
        "intervals.\n\n";
  // The thesis' figures beside ours, as bars.
  std::vector<std::string> labels;
  std::vector<double> thesis_p, thesis_t;
  std::vector<Bar> ours_p, ours_t;
  for (const char* name : {"random", "tsp", "plsa"}) {
    const PolicySummary* ours = Find(summaries, name);
    if (!ours) continue;
    labels.push_back(name);
    thesis_p.push_back(Ch9Figures().at(name).p_first);
    thesis_t.push_back(Ch9Figures().at(name).time_s);
    ours_p.push_back({name, ours->p_first_correct, ours->p_first_correct_ci95.lo,
                      ours->p_first_correct_ci95.hi});
    const auto& t = ours->mean_time_to_container_s;
    const auto& ci = ours->mean_time_to_container_ci95;
    ours_t.push_back({name, t ? *t : NAN, ci ? ci->lo : NAN, ci ? ci->hi : NAN});
  }
  if (labels.empty()) return;
  std::string why;
  const std::string p_png = "plots/ch9_p_first_" + variant + ".png";
  const std::string t_png = "plots/ch9_time_" + variant + ".png";
  if (PlotBarPairs(labels, "thesis (real robot)", thesis_p, "here, 95% Wilson", ours_p,
                   "P(first container correct): the thesis (ch. 9) beside ours", "P(first correct)",
                   out_dir + "/" + p_png, &why)) {
    os << "![ch. 9 P(first correct), thesis beside ours](" << p_png << ")\n";
  }
  if (PlotBarPairs(labels, "thesis (wall-clock s)", thesis_t, "here (sim s), 95% bootstrap", ours_t,
                   "Time to the right container: the thesis (ch. 9) beside ours", "seconds",
                   out_dir + "/" + t_png, &why)) {
    os << "![ch. 9 time to container, thesis beside ours](" << t_png << ")\n";
  } else {
    os << "(no plot: " << why << ")\n";
  }
  os << "\n";
}

std::vector<ResultRow> RowsOf(const std::vector<ResultRow>& rows, const std::string& variant) {
  std::vector<ResultRow> out;
  for (const auto& r : rows) {
    if (r.variant == variant) out.push_back(r);
  }
  return out;
}

// One variant: its summary and the thesis' figures where it reproduces an experiment.
void WriteVariant(std::ostream& os, const std::string& h, const std::string& out_dir,
                  const scenarios::SuiteVariant& variant, const std::vector<ResultRow>& rows) {
  const scenarios::Scenario& scenario = variant.scenario;
  const auto summaries = Summarize(rows, scenario.policies);
  os << h << " Summary\n\n"
     << "- seeds " << scenario.seeds.first << ".." << scenario.seeds.last << ", "
     << scenario.queries.count << " queries per episode, policies: ";
  for (std::size_t i = 0; i < scenario.policies.size(); ++i)
    os << (i ? ", " : "") << scenario.policies[i];
  os << "\n- time to container is sim time"
     << (scenario.metrics_exclude_inspection_time ? ", table inspection excluded (as in the thesis)"
                                                  : "")
     << "; rates with 95% Wilson intervals, mean times with 95% bootstrap intervals\n\n"
     << SummaryMarkdown(summaries) << "\n";
  bool privileged = false;
  for (const auto& r : rows) privileged = privileged || !r.privileges.empty();
  if (privileged) {
    os << "Rows of `ground_truth` use the privileged `ground_truth_container` oracle: an upper "
          "bound, not a policy a robot could run.\n\n";
  }
  if (scenario.scene.generator == "thesis_two_rooms" &&
      scenario.queries.task == scenarios::Task::kRank) {
    WriteCh4(os, h, scenario, summaries);
  } else if (scenario.scene.generator == "thesis_two_rooms") {
    WriteCh9(os, h, out_dir, variant.id, scenario, summaries);
  }
  if (scenario.passive_learning.wander_s > 0) WriteBufferSection(os, h, out_dir, variant);
}

// A metric per policy over the sweep's points, one table per swept key's combination.
void WriteSweep(std::ostream& os, const std::string& out_dir, const scenarios::Suite& suite,
                const std::vector<ResultRow>& rows) {
  os << "## Over the sweep (";
  for (std::size_t i = 0; i < suite.sweep_keys.size(); ++i)
    os << (i ? ", " : "") << "`" << suite.sweep_keys[i] << "`";
  os << ")\n\nP(first container correct) [95% Wilson] and mean time to the right container "
        "[95% bootstrap] per policy at each point.\n\n| variant | policy | P(first correct) | "
        "success | time to container (s) |\n|---|---|---|---|---|\n";
  for (const auto& v : suite.variants) {
    for (const auto& s : Summarize(RowsOf(rows, v.id), v.scenario.policies)) {
      if (s.episodes == 0) continue;
      os << "| " << MarkdownText(v.id) << " | " << MarkdownText(s.policy) << " | "
         << Fmt(s.p_first_correct) << " [" << Fmt(s.p_first_correct_ci95.lo) << ", "
         << Fmt(s.p_first_correct_ci95.hi) << "] | " << Fmt(s.success_rate) << " ["
         << Fmt(s.success_rate_ci95.lo) << ", " << Fmt(s.success_rate_ci95.hi) << "] | "
         << (s.mean_time_to_container_s
                 ? Fmt(*s.mean_time_to_container_s, "%.1f") + " [" +
                       Fmt(s.mean_time_to_container_ci95->lo, "%.1f") + ", " +
                       Fmt(s.mean_time_to_container_ci95->hi, "%.1f") + "]"
                 : "-")
         << " |\n";
    }
  }
  os << "\n";
  // Lines over each numeric swept key; the other keys split the series.
  for (const std::string& key : suite.sweep_keys) {
    std::map<std::string, std::vector<SeriesPoint>> p_first, time;
    bool numeric = true;
    for (const auto& v : suite.variants) {
      double x = 0.0;
      std::string others;
      for (const auto& [k, value] : v.params) {
        if (k == key) {
          char* end = nullptr;
          x = std::strtod(value.c_str(), &end);
          numeric = numeric && end && *end == '\0' && !value.empty();
        } else {
          others += ", " + k.substr(k.rfind('.') + 1) + "=" + value;
        }
      }
      for (const auto& s : Summarize(RowsOf(rows, v.id), v.scenario.policies)) {
        if (s.episodes == 0) continue;
        p_first[s.policy + others].push_back(
            {x, s.p_first_correct, s.p_first_correct_ci95.lo, s.p_first_correct_ci95.hi});
        if (s.mean_time_to_container_s) {
          time[s.policy + others].push_back({x, *s.mean_time_to_container_s,
                                             s.mean_time_to_container_ci95->lo,
                                             s.mean_time_to_container_ci95->hi});
        }
      }
    }
    if (!numeric) continue;
    const std::string name = key.substr(key.rfind('.') + 1);
    std::string why;
    const std::string p_png = "plots/sweep_p_first_" + name + ".png";
    const std::string t_png = "plots/sweep_time_" + name + ".png";
    if (PlotLines(p_first, "P(first container correct) over " + key, key,
                  "P(first correct), 95% Wilson", out_dir + "/" + p_png, &why)) {
      os << "![P(first correct) over " << key << "](" << p_png << ")\n";
    }
    if (PlotLines(time, "Mean time to the right container over " + key, key,
                  "seconds (sim), 95% bootstrap", out_dir + "/" + t_png, &why)) {
      os << "![time to container over " << key << "](" << t_png << ")\n";
    }
    os << "\n";
  }
}

// Every policy pooled over the variants: P(first correct) with its interval and the
// distribution of the time to the right container.
void WritePlots(std::ostream& os, const std::string& out_dir, const scenarios::Suite& suite,
                const std::vector<ResultRow>& rows) {
  const auto summaries = Summarize(rows, suite.variants.front().scenario.policies);
  std::vector<Bar> bars;
  std::map<std::string, std::vector<double>> times;
  for (const auto& s : summaries) {
    if (s.episodes == 0) continue;
    bars.push_back(
        {s.policy, s.p_first_correct, s.p_first_correct_ci95.lo, s.p_first_correct_ci95.hi});
  }
  for (const auto& r : rows) {
    if (r.time_to_container_s) times[r.policy].push_back(*r.time_to_container_s);
  }
  if (bars.empty()) return;
  const std::string pooled =
      suite.variants.size() > 1
          ? ", pooled over the " + std::to_string(suite.variants.size()) + " variants"
          : "";
  os << "## Plots\n\n";
  std::string why;
  if (PlotBars(bars, "P(first container correct) per policy, 95% Wilson" + pooled,
               "P(first correct)", true, out_dir + "/plots/p_first.png", &why)) {
    os << "![P(first correct) per policy](plots/p_first.png)\n";
  } else {
    os << "(no plot: " << why << ")\n";
  }
  if (PlotEcdf(times, "Time to the right container (queries that reached it)" + pooled,
               "sim seconds", out_dir + "/plots/time_ecdf.png", &why)) {
    os << "![time to container, ECDF](plots/time_ecdf.png)\n";
  }
  os << "\n";
}

constexpr std::size_t kEpisodesShown = 40;  // with map and timeline; the rest as a list

std::string PValue(double p) { return p < 0.001 ? "< 0.001" : Fmt(p, "%.3f"); }

void WritePaired(std::ostream& os, const std::string& out_dir,
                 const std::vector<PairedComparison>& comparisons) {
  if (comparisons.empty()) return;
  os << "## Paired comparisons\n\n"
     << "Each pair is one query both policies ran: the same home, start and request (same "
        "variant, seed and query). Difference = first minus second policy; against "
        "`ground_truth` it is the regret. Mean difference with a 95% paired bootstrap interval, "
        "a two-sided sign-flip permutation test, and the seeds a true difference of this size "
        "needs for 80% power at alpha 0.05.\n\n"
     << "| metric | policies | pairs | mean difference [95% CI] | p | seeds needed |\n"
     << "|---|---|---|---|---|---|\n";
  for (const auto& c : comparisons) {
    const bool time = c.metric == PairedMetric::kTimeToContainer;
    const char* f = time ? "%+.1f" : "%+.2f";
    os << "| " << PairedMetricName(c.metric) << (time ? " (s)" : "") << " | " << c.a << " − " << c.b
       << " | " << c.pairs << " | " << Fmt(c.mean_difference, f) << " [" << Fmt(c.ci95.lo, f)
       << ", " << Fmt(c.ci95.hi, f) << "] | " << PValue(c.p_value) << " | "
       << (c.seeds_needed
               ? std::to_string(*c.seeds_needed) + " (have " + std::to_string(c.seeds) + ")"
               : std::string("- (no difference)"))
       << " |\n";
  }
  os << "\n";
  std::vector<Bar> diffs;
  for (const auto& c : comparisons) {
    if (c.metric == PairedMetric::kTimeToContainer && c.pairs > 1) {
      diffs.push_back({c.a + " - " + c.b, c.mean_difference, c.ci95.lo, c.ci95.hi});
    }
  }
  std::string why;
  if (PlotDifferences(diffs, "Paired difference in time to the right container, 95% bootstrap",
                      "seconds (first minus second policy; vs ground_truth: the regret)",
                      out_dir + "/plots/paired_time.png", &why)) {
    os << "![paired differences](plots/paired_time.png)\n\n";
  }
}

}  // namespace

// How much of the failure each module causes: per policy, the rows grouped by the modules the
// scenario swapped for ground truth (`privileges`), each group's success against the group with
// none on the same seeds and queries.
void WriteAblation(std::ostream& os, const std::vector<ResultRow>& rows) {
  using Key = std::tuple<long long, int, std::string>;  // seed, query index, query
  std::map<std::string, std::map<std::string, std::map<Key, const ResultRow*>>> groups;
  for (const auto& r : rows) {
    std::string swaps;
    std::stringstream list(r.privileges);
    for (std::string p; std::getline(list, p, ',');) {
      if (p != "ground_truth_container") swaps += (swaps.empty() ? "" : ", ") + p;
    }
    groups[r.policy][swaps][Key{r.seed, r.query_index, r.query}] = &r;
  }
  bool any = false;
  for (const auto& [policy, by_swaps] : groups) any = any || by_swaps.size() > 1;
  if (!any) return;
  os << "## Ablation: failure by module\n\n"
        "The same seeds and queries with modules swapped for ground truth (the scenario's "
        "`privileges`). The gain is the success rate over the queries both rows ran minus that "
        "without a swap (95% paired bootstrap interval, sign-flip p): the share of queries the "
        "module's errors cost.\n\n"
        "| policy | ground truth for | queries | success [95% Wilson] | gain over none | "
        "failures |\n|---|---|---|---|---|---|\n";
  for (const auto& [policy, by_swaps] : groups) {
    const auto none = by_swaps.find("");
    for (const auto& [swaps, by_key] : by_swaps) {
      int ok = 0;
      std::map<std::string, int> reasons;
      for (const auto& [key, r] : by_key) {
        ok += r->status == RowStatus::kSuccess;
        if (r->status != RowStatus::kSuccess) ++reasons[r->failure_reason];
      }
      const int n = static_cast<int>(by_key.size());
      const Interval ci = WilsonInterval(ok, n);
      os << "| " << MarkdownText(policy) << " | " << (swaps.empty() ? "none" : swaps) << " | " << n
         << " | " << Fmt(n ? static_cast<double>(ok) / n : 0.0) << " [" << Fmt(ci.lo) << ", "
         << Fmt(ci.hi) << "] | ";
      if (none != by_swaps.end() && !swaps.empty()) {
        std::vector<double> gains;  // per query both ran: +1, 0 or -1
        for (const auto& [key, r] : by_key) {
          const auto base = none->second.find(key);
          if (base == none->second.end()) continue;
          gains.push_back((r->status == RowStatus::kSuccess) -
                          (base->second->status == RowStatus::kSuccess));
        }
        if (gains.empty()) {
          os << "-";
        } else {
          double mean = 0;
          for (double g : gains) mean += g / gains.size();
          const Interval g_ci = BootstrapMeanInterval(gains);
          os << (mean >= 0 ? "+" : "") << Fmt(mean) << " [" << Fmt(g_ci.lo) << ", " << Fmt(g_ci.hi)
             << "], p " << PValue(SignFlipPValue(gains)) << " (" << gains.size() << " queries)";
        }
      } else {
        os << "-";
      }
      os << " | ";
      bool first = true;
      for (const auto& [reason, count] : reasons) {
        os << (first ? "" : ", ") << reason << " x" << count;
        first = false;
      }
      os << (reasons.empty() ? "none" : "") << " |\n";
    }
  }
  os << "\n";
}

void WriteReport(const std::string& out_dir, const scenarios::Suite& suite,
                 const std::vector<ResultRow>& rows) {
  const std::string path = out_dir + "/report.md";
  if (!GnuplotInstalled()) {
    std::cerr << "seekbench: warning: " << kNoGnuplot << ", so " << path << " has no plots\n";
  }
  std::filesystem::create_directories(out_dir + "/plots");
  std::ostringstream os;
  os << "# seekbench report: " << MarkdownText(suite.name) << "\n\n"
     << "- " << (suite.variants.size() == 1 ? "scenario" : "suite")
     << " file: " << MarkdownCode(suite.source_file)
     << " (resolved: `suite.resolved.yaml`, `resolved/`)\n"
     << "- code version `"
     << (rows.empty() ? std::string(CodeVersion()) : rows.front().code_version)
     << "`, results in `results.sqlite`";
  if (suite.variants.size() > 1) os << ", " << suite.variants.size() << " variants";
  os << "\n\n";
  const bool one = suite.variants.size() == 1;
  for (const auto& v : suite.variants) {
    if (!one) os << "## " << MarkdownText(v.id) << "\n\n";
    WriteVariant(os, one ? "##" : "###", out_dir, v, RowsOf(rows, v.id));
  }
  WritePlots(os, out_dir, suite, rows);
  if (!suite.sweep_keys.empty()) WriteSweep(os, out_dir, suite, rows);
  WritePaired(os, out_dir, CompareAll(rows, suite.variants.front().scenario.policies));
  WriteAblation(os, rows);
  WriteStageFunnels(os, out_dir, suite, rows);
  WriteOutcomes(os, rows);
  WriteVerification(os, rows);
  os << "## Episodes\n\nTop-down maps: the robot's true path per query (one colour each), the "
        "target as a star, numbers at the approach points in visiting order; below each, the "
        "executive's timeline.";
  std::map<std::tuple<std::string, std::string, long long>, std::pair<int, int>> episodes;
  std::map<std::string, scenarios::Task> task;  // per variant: what a success is
  for (const auto& v : suite.variants) task[v.id] = v.scenario.queries.task;
  for (const auto& r : rows) {
    auto& e = episodes[{r.variant, r.policy, r.seed}];
    e.first += r.status == RowStatus::kSuccess;
    ++e.second;
  }
  if (episodes.size() > kEpisodesShown) {
    os << " The first " << kEpisodesShown << " of " << episodes.size()
       << " episodes are shown; every episode's files are under `episodes/`.";
  }
  os << "\n\n";
  std::size_t shown = 0;
  for (const auto& [key, counts] : episodes) {
    const std::string id = EpisodeId(std::get<0>(key), std::get<1>(key), std::get<2>(key));
    const scenarios::Task t = task[std::get<0>(key)];
    const std::string outcome = std::to_string(counts.first) + "/" + std::to_string(counts.second) +
                                (t == scenarios::Task::kRank      ? " ranked right"
                                 : t == scenarios::Task::kDeliver ? " delivered"
                                                                  : " found");
    if (shown++ >= kEpisodesShown) {
      os << "- " << MarkdownText(id) << ": " << outcome << "\n";
      continue;
    }
    os << "### " << MarkdownText(id) << ": " << outcome << "\n\n";
    if (std::filesystem::exists(out_dir + "/episodes/" + id + ".png")) {
      os << "![" << id << "](episodes/" << id << ".png)\n\n";
    }
    // A video of the episode (`report --videos N`, or `video --out episodes/<id>.mp4`).
    if (std::filesystem::exists(out_dir + "/episodes/" + id + ".mp4")) {
      os << "![video of " << id << "](episodes/" << id << ".mp4)\n\n";
    }
    std::ifstream timeline(out_dir + "/episodes/" + id + ".timeline.txt");
    if (timeline) {
      std::stringstream text;
      text << timeline.rdbuf();
      std::string t = text.str();
      if (!t.empty() && t.back() != '\n') t += '\n';
      const std::string fence = MarkdownFence(t);  // a line of the timeline never closes it
      os << fence << "text\n" << t << fence << "\n\n";
    }
  }
  WriteFileAtomically(path, os.str());
  WriteHtmlReport(out_dir);
}

}  // namespace seekbench::eval
