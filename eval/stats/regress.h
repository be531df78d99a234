#pragma once
/// Regression gates: a baseline (baselines/<suite>.json) holds a digest of every result row's
/// deterministic outcome and each policy's metrics with their intervals. A run matches it
/// exactly (same rows, same trajectories) or, after an intended change, no metric leaves its
/// band: a metric regresses when it moved by more than its tolerance and left the baseline's
/// 95% interval (a change that small samples cannot tell from chance does not fail).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "eval/stats/stats.h"
#include "eval/store/result.h"
#include "scenarios/suite.h"

namespace seekbench::eval {

/// One metric of one variant and policy.
struct BaselineMetric {
  std::string variant, policy, metric;
  std::optional<double> value;  // null: undefined (no rows with a time, say)
  std::optional<Interval> ci95;
  int n{0};
};

struct Baseline {
  std::string suite;
  std::string code_version;
  /// Tolerance per metric name: a metric fails when it moved by more than this and left the
  /// baseline's 95% interval; metrics without one must not move at all. A key
  /// "<policy>/<metric>" sets that policy's band, which fails beyond it whatever the interval.
  std::map<std::string, double> tolerance;
  std::vector<BaselineMetric> metrics;
  /// "<variant>/<policy>_seed<N>/q<i>" -> digest of the row's deterministic outcome.
  std::map<std::string, std::string> rows;
};

/// The default tolerances: rates 0.15, time 5 s, SPL 0.1, collisions and replans 0.5 a query.
std::map<std::string, double> DefaultTolerance();

/// The baseline of `rows` (one suite, one code version).
Baseline MakeBaseline(const scenarios::Suite& suite, const std::vector<ResultRow>& rows,
                      const std::map<std::string, double>& tolerance);

std::string BaselineJson(const Baseline& baseline);
/// @throws ConfigError naming `path` and what is wrong.
Baseline LoadBaseline(const std::string& path);

/// What moved between a baseline and a run.
struct RegressResult {
  bool identical{false};  // every row digest equal
  int rows_changed{0}, rows_missing{0}, rows_new{0};
  std::vector<std::string> row_changes;  // the first few, for the message
  struct Move {
    BaselineMetric before, after;
    double tolerance{0.0};
    bool out_of_band{false};
  };
  std::vector<Move> moves;  // metrics whose value changed
  bool passed{false};
};

/// `exact`: any row difference fails (for unchanged code); otherwise tolerance bands decide.
RegressResult Regress(const Baseline& baseline, const Baseline& current, bool exact);

/// Human-readable: which metric moved, by how much, with its interval.
std::string FormatRegress(const RegressResult& result, bool exact);
std::string RegressJson(const RegressResult& result);

}  // namespace seekbench::eval
