#include <iostream>

#include "core/error.h"
#include "eval/cli/verbs.h"
#include "eval/episode/load.h"
#include "eval/report/report.h"
#include "eval/report/summary_format.h"
#include "eval/run/suite_runner.h"
#include "eval/stats/stats.h"

namespace seekbench::eval {

void PrintSuiteSummary(const scenarios::Suite& suite, const std::vector<ResultRow>& rows,
                       bool json) {
  const std::vector<std::string>& order = suite.variants.front().scenario.policies;
  const auto pooled = Summarize(rows, order);
  if (suite.variants.size() == 1) {
    std::cout << (json ? SummaryJson(suite.name, pooled) + "\n" : FormatSummaryTable(pooled));
    return;
  }
  std::vector<VariantSummaries> variants;
  for (const auto& v : suite.variants) {
    std::vector<ResultRow> mine;
    for (const auto& r : rows) {
      if (r.variant == v.id) mine.push_back(r);
    }
    variants.push_back({v.id, v.ParamsJson(), Summarize(mine, v.scenario.policies)});
  }
  if (json) {
    std::cout << SuiteSummaryJson(suite.name, pooled, variants) << "\n";
    return;
  }
  for (const auto& v : variants)
    std::cout << v.id << "\n" << FormatSummaryTable(v.summaries) << "\n";
}

int RunVerb(const RunArgs& a) {
  std::vector<std::string> overrides = a.overrides;
  if (!a.seeds.empty()) overrides.push_back("seeds=" + a.seeds);
  if (!a.policies.empty()) overrides.push_back("policies=" + a.policies);
  SuiteOptions opt;
  opt.shard = a.shard.empty() ? Shard{} : ParseShard(a.shard);
  const scenarios::Suite suite = LoadSuiteFile(a.scenario, overrides);
  opt.out_dir = a.out_dir;
  opt.models_path = a.models;
  opt.workers = a.workers;
  opt.pictures = !a.no_pictures;
  opt.replay_sensors = a.log_sensors;
  opt.share_passive = !a.unshared;
  opt.thread_at_fork = a.thread_at_fork;
  opt.rerun_failed = a.rerun_failed;
  opt.store_max_pages = a.store_max_pages;
  const SuiteOutcome outcome = RunSuite(suite, opt);
  WriteReport(outcome.out_dir, suite, outcome.rows);
  PrintSuiteSummary(suite, outcome.rows, a.json);
  std::cerr << "seekbench: " << outcome.episodes_run << " episodes run (" << outcome.episodes_failed
            << " failed to run), " << outcome.episodes_skipped << " already stored; results in "
            << outcome.out_dir << "/results.sqlite, report in " << outcome.out_dir
            << "/report.md\n";
  return 0;
}

}  // namespace seekbench::eval
