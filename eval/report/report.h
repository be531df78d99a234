#pragma once
/// report.md for a run: the summary table with intervals, failure reasons, the thesis'
/// figures beside ours where the scenario reproduces a thesis experiment, and the per-episode
/// top-down pictures.

#include <string>
#include <vector>

#include "eval/stats/stats.h"
#include "eval/store/result.h"
#include "scenarios/suite.h"

namespace seekbench::eval {

/// Writes `<out_dir>/report.md` atomically. @throws std::runtime_error.
/// `rows`: the suite's rows of one code version.
void WriteReport(const std::string& out_dir, const scenarios::Suite& suite,
                 const std::vector<ResultRow>& rows);

}  // namespace seekbench::eval
