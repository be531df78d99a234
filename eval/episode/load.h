#pragma once
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "scenarios/suite.h"

namespace seekbench::eval {

/// LoadScenario with this build's registries of policies and scene generators.
/// @throws ConfigError.
scenarios::Scenario LoadScenarioFile(const std::string& path,
                                     const std::vector<std::string>& overrides);

/// A suite file, or a scenario file as a one-scenario suite; `overrides` apply to every
/// scenario. @throws ConfigError.
scenarios::Suite LoadSuiteFile(const std::string& path, const std::vector<std::string>& overrides);

/// The suite a results folder was run with, from its suite.resolved.yaml and resolved/*.yaml.
/// @throws ConfigError naming the missing or bad file.
scenarios::Suite LoadResultsSuite(const std::string& out_dir);

}  // namespace seekbench::eval
