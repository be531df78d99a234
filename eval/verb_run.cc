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
  const scenarios::Scenario scenario = LoadScenarioFile(a.scenario, overrides);
  SuiteOptions opt;
  opt.out_dir = a.out_dir;
  opt.models_path = a.models;
  opt.workers = a.workers;
  opt.pictures = !a.no_pictures;
  const SuiteOutcome outcome = RunSuite(scenario, opt);
  const auto summaries = Summarize(outcome.rows, scenario.policies);
  WriteReport(outcome.out_dir, scenario, summaries, outcome.rows);
  if (a.json) {
    std::cout << SummaryJson(scenario.name, summaries) << std::endl;
  } else {
    std::cout << FormatSummaryTable(summaries);
  }
  std::cerr << "seekbench: " << outcome.episodes_run << " episodes run, "
            << outcome.episodes_skipped << " already stored; results in " << outcome.out_dir
            << "/results.sqlite, report in " << outcome.out_dir << "/report.md\n";
  return 0;
}

}  // namespace seekbench::eval
