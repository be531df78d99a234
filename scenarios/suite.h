#pragma once
/// A suite: scenarios x seeds x policies, with an optional grid over scenario keys (a sweep)
/// and the limits each episode runs under. A plain scenario file is a one-scenario suite.
///
///   suite: misplaced_sweep
///   scenarios:                       # paths relative to this file
///     - ../procedural/plsa_misplaced.yaml
///     - {file: ../thesis/ch9_policies.yaml, overrides: {queries.count: 3}}
///   seeds: 0..9                      # optional: replaces every scenario's seeds
///   policies: [tsp, plsa]            # optional: replaces every scenario's policies
///                                    # (an entry's own overrides of either win)
///   sweep:                           # optional: every combination, for every scenario
///     scene.misplaced_rate: [0, 0.1, 0.3]
///   episode: {timeout_s: 1800, memory_mb: 4096}

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/scenario.h"

namespace seekbench::scenarios {

/// One scenario at one point of the sweep: what the runner runs seeds x policies of.
struct SuiteVariant {
  Scenario scenario;
  /// Names the variant's folders and rows: the scenario name, then "~key=value" per sweep key
  /// (the key's last part), e.g. "procedural_plsa_misplaced~misplaced_rate=0.1".
  std::string id;
  std::vector<std::pair<std::string, std::string>> params;  // sweep key, value as YAML
  /// The sweep point as one JSON object ({"scene.misplaced_rate": 0.1}); "" without a sweep.
  std::string ParamsJson() const;
};

/// Limits on each episode's process.
struct EpisodeLimits {
  double timeout_s{1800.0};  // wall clock
  double memory_mb{0.0};     // resident memory; 0: no limit
};

struct Suite {
  std::string name;
  std::string source_file;
  std::vector<SuiteVariant> variants;  // scenario order, then sweep order (last key fastest)
  std::vector<std::string> sweep_keys;
  EpisodeLimits limits;
};

/// True if the YAML file at `path` is a suite (has a top-level `scenarios` list).
/// @throws ConfigError for a missing or malformed file.
bool IsSuiteFile(const std::string& path);

/// Loads a scenario; the suite loader calls it for every scenario and sweep point.
using ScenarioLoader =
    std::function<Scenario(const std::string& path, const std::vector<std::string>& overrides)>;

/// Loads a suite file. `overrides` ("a.b=value", e.g. from the command line) apply to every
/// scenario after the suite's own. Sweep values are checked by loading every variant, so an
/// unknown sweep key fails here naming the suite's file, line and key.
/// @throws ConfigError.
Suite LoadSuite(const std::string& path, const std::vector<std::string>& overrides,
                const ScenarioLoader& load);

/// The one-scenario suite of a scenario file (suite name = scenario name).
Suite SuiteOfScenario(Scenario scenario);

/// The resolved suite as YAML: name, limits, sweep, and per variant its id, params and
/// resolved scenario.
std::string ResolvedSuiteYaml(const Suite& suite);

}  // namespace seekbench::scenarios
