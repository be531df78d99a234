#include <iostream>

#include "core/error.h"
#include "eval/load.h"
#include "eval/report.h"
#include "eval/stats.h"
#include "eval/suite_runner.h"
#include "eval/summary_format.h"
#include "eval/verbs.h"

namespace seekbench::eval {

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
  opt.rerun_failed = a.rerun_failed;
  opt.store_max_pages = a.store_max_pages;
  const SuiteOutcome outcome = RunSuite(suite, opt);
  WriteReport(outcome.out_dir, suite, outcome.rows);
  const auto summaries = Summarize(outcome.rows, suite.variants.front().scenario.policies);
  if (a.json) {
    std::cout << SummaryJson(suite.name, summaries) << std::endl;
  } else {
    std::cout << FormatSummaryTable(summaries);
  }
  std::cerr << "seekbench: " << outcome.episodes_run << " episodes run (" << outcome.episodes_failed
            << " failed to run), " << outcome.episodes_skipped << " already stored; results in "
            << outcome.out_dir << "/results.sqlite, report in " << outcome.out_dir
            << "/report.md\n";
  return 0;
}

}  // namespace seekbench::eval
