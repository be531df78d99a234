#pragma once
/// expected_time's temperature, fitted on training episodes (never the evaluated ones): the T
/// that maximizes the likelihood of the tables that held the objects under
/// P(table) = softmax(SS / T) over the tables the robot had pictures of when it was asked.

#include <string>
#include <vector>

#include "eval/store/result.h"

namespace seekbench::eval {

struct TemperatureFit {
  double temperature{0};
  double mean_log_likelihood{0};     // per query, at the fitted T
  double uniform_log_likelihood{0};  // the same queries with every table equally likely
  int queries{0};                    // rows used: scores known, target among the scored
  int skipped{0};                    // rows without scores or with the target unseen
  double top1{0};                    // fraction whose highest SS was the target's table
};

/// Parses a row's semantic_scores ("[0.41,null,0.2]"). @throws std::invalid_argument.
std::vector<std::optional<double>> ParseScores(const std::string& json);

/// Golden-section search over log T in [1e-3, 10]. @throws std::invalid_argument if no row
/// has scores.
TemperatureFit FitTemperature(const std::vector<ResultRow>& rows);

}  // namespace seekbench::eval
