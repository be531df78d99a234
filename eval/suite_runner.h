#pragma once
/// Runs a scenario's episodes (seeds x policies), each in its own process, and keeps every
/// finished episode in the result store (one transaction each), so a killed run resumes
/// where it stopped. A crash, signal or wall-clock timeout becomes that episode's recorded
/// failure; the suite goes on.

#include <string>
#include <vector>

#include "eval/result.h"
#include "scenarios/scenario.h"

namespace seekbench::eval {

struct SuiteOptions {
  std::string out_dir;      // default: out/<scenario name>
  std::string models_path;  // the recognizer (seekbench train recognizer): folder or file
  int workers{1};
  double episode_wall_timeout_s{1800.0};
  bool pictures{true};  // a top-down trajectory picture per episode
};

struct SuiteOutcome {
  std::string out_dir;
  std::vector<ResultRow> rows;  // this run's rows (requested seeds and policies), from the store
  int episodes_run{0};
  int episodes_skipped{0};  // already in the store
};

/// The code version stamped into rows (git describe at configure time).
const char* CodeVersion();

/// @throws ConfigError / std::runtime_error for bad input (missing models) before any output
/// is written.
SuiteOutcome RunSuite(const scenarios::Scenario& scenario, const SuiteOptions& options);

}  // namespace seekbench::eval
