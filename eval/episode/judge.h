#pragma once
/// The judge: scores an episode trace against ground truth. Nothing flows back to the agent.

#include <vector>

#include "eval/episode/episode.h"
#include "eval/store/result.h"

namespace seekbench::eval {

struct JudgeParams {
  /// A found query succeeds when the true object nearest the reported position (by distance to
  /// its bounding box) is the target and the position lies within this of its box, in 3D;
  /// a neighbour reported is `wrong_object`, a point beside the target `off_target`.
  double found_tolerance_m{0.10};
  double arrival_tolerance_m{1.5};  // true base distance to the table edge at "arrived"
  bool exclude_inspection_time{true};
};

/// The object whose true box lies nearest p_W (ties: the nearer centre), or -1 without
/// objects; its distance to the box in *distance_m (0 inside). Index as in `objects_W`.
int NearestObject(const std::vector<TrueBox>& objects_W, const Eigen::Vector3d& p_W,
                  double* distance_m);

/// One row per query, with the metric fields filled (keys are the caller's).
std::vector<ResultRow> Score(const EpisodeTrace& trace, const JudgeParams& params);

}  // namespace seekbench::eval
