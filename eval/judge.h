#pragma once
/// The judge: scores an episode trace against ground truth. Nothing flows back to the agent.

#include <vector>

#include "eval/episode.h"
#include "eval/result.h"

namespace seekbench::eval {

struct JudgeParams {
  double found_tolerance_m{0.20};   // reported position vs the target's true position
  double arrival_tolerance_m{1.5};  // true base distance to the table edge at "arrived"
  bool exclude_inspection_time{true};
};

/// One row per query, with the metric fields filled (keys are the caller's).
std::vector<ResultRow> Score(const EpisodeTrace& trace, const JudgeParams& params);

}  // namespace seekbench::eval
