#include "eval/load.h"

#include "planning/search_policy.h"
#include "scenes/generate.h"

namespace seekbench::eval {

scenarios::Scenario LoadScenarioFile(const std::string& path,
                                     const std::vector<std::string>& overrides) {
  scenarios::LoadOptions opt;
  opt.known_policies = planning::SearchPolicyNames();
  opt.known_generators = scenes::GeneratorNames();
  return scenarios::LoadScenario(path, overrides, opt);
}

}  // namespace seekbench::eval
