#pragma once
#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace seekbench::eval {

/// LoadScenario with this build's registries of policies and scene generators.
/// @throws ConfigError.
scenarios::Scenario LoadScenarioFile(const std::string& path,
                                     const std::vector<std::string>& overrides);

}  // namespace seekbench::eval
