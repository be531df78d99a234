#pragma once
/// Result rows as YAML: how an episode's worker process hands its rows to the suite runner.

#include <string>
#include <vector>

#include "eval/result.h"

namespace seekbench::eval {

std::string RowsToYaml(const std::vector<ResultRow>& rows, const std::string& episode_failure);
/// @throws std::runtime_error on malformed input.
std::vector<ResultRow> RowsFromYaml(const std::string& yaml, std::string* episode_failure);

}  // namespace seekbench::eval
