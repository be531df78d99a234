#include "eval/episode/load.h"

#include <filesystem>

#include "core/yaml_util.h"
#include "planning/search_policy.h"
#include "scenes/generate.h"

namespace seekbench::eval {

scenarios::Scenario LoadScenarioFile(const std::string& path,
                                     const std::vector<std::string>& overrides) {
  scenarios::LoadOptions opt;
  opt.known_policies = planning::SearchPolicyNames();
  return scenarios::LoadScenario(path, overrides, opt);
}

scenarios::Suite LoadSuiteFile(const std::string& path, const std::vector<std::string>& overrides) {
  if (scenarios::IsSuiteFile(path)) return scenarios::LoadSuite(path, overrides, LoadScenarioFile);
  return scenarios::SuiteOfScenario(LoadScenarioFile(path, overrides));
}

scenarios::Suite LoadResultsSuite(const std::string& out_dir) {
  const std::string path = out_dir + "/suite.resolved.yaml";
  // A results folder from before suites: one scenario, resolved next to the store.
  if (!std::filesystem::is_regular_file(path) &&
      std::filesystem::is_regular_file(out_dir + "/scenario.resolved.yaml")) {
    return scenarios::SuiteOfScenario(LoadScenarioFile(out_dir + "/scenario.resolved.yaml", {}));
  }
  if (!std::filesystem::is_regular_file(path)) {
    throw ConfigError(path + ": missing; is " + out_dir +
                      " a results folder (seekbench run / suite run --out)?");
  }
  const YAML::Node root = LoadYamlFile(path);
  scenarios::Suite suite;
  suite.name = root["suite"].as<std::string>("");
  suite.source_file = root["source_file"].as<std::string>("");
  if (root["episode"]) {
    suite.limits.timeout_s = root["episode"]["timeout_s"].as<double>(suite.limits.timeout_s);
    suite.limits.memory_mb = root["episode"]["memory_mb"].as<double>(0.0);
  }
  for (const auto& k : root["sweep"]) suite.sweep_keys.push_back(k.as<std::string>());
  for (const auto& v : root["variants"]) {
    scenarios::SuiteVariant variant;
    variant.id = v["id"].as<std::string>("");
    const std::string file = out_dir + "/resolved/" + variant.id + ".yaml";
    if (!std::filesystem::is_regular_file(file)) {
      throw ConfigError(path + ": variant '" + variant.id + "' has no " + file);
    }
    variant.scenario = LoadScenarioFile(file, {});
    for (const auto& kv : v["params"]) {
      YAML::Emitter e;
      e << YAML::Flow << kv.second;
      variant.params.emplace_back(kv.first.as<std::string>(),
                                  kv.second.IsScalar() ? kv.second.Scalar() : e.c_str());
    }
    suite.variants.push_back(std::move(variant));
  }
  if (suite.name.empty() || suite.variants.empty()) {
    throw ConfigError(path + ": expected a suite name and at least one variant");
  }
  return suite;
}

}  // namespace seekbench::eval
