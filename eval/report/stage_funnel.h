#pragma once
/// The delivery funnel (HomeRobot OVMM's stages): for each delivery variant and policy, the
/// share of queries that reached found, picked, carried and delivered, with what happened on
/// the way (grasp attempts, drops, arm contacts), as a table and a grouped-bar plot.

#include <ostream>
#include <string>
#include <vector>

#include "eval/store/result.h"
#include "scenarios/suite.h"

namespace seekbench::eval {

/// One policy's funnel over a set of rows.
struct StageFunnel {
  int queries{0};
  int found{0}, picked{0}, carried{0}, delivered{0};  // queries that reached each stage
  int grasp_attempts{0}, drops{0}, arm_collisions{0};
  std::vector<double> delivered_s;  // sim time to delivery, of the queries delivered
};
StageFunnel FunnelOf(const std::vector<ResultRow>& rows, const std::string& policy);

/// The section for every variant whose scenario delivers (queries.task: deliver), with its
/// plot under `<out_dir>/plots/`; nothing without one.
void WriteStageFunnels(std::ostream& os, const std::string& out_dir, const scenarios::Suite& suite,
                       const std::vector<ResultRow>& rows);

}  // namespace seekbench::eval
