// A scenario file with overrides: the input's lines before a "---" line are "key=value"
// overrides, the rest is the YAML file.
#include <sstream>

#include "eval/fuzz/fuzz_input.h"
#include "scenarios/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace seekbench;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  std::size_t yaml_at = 0;
  if (const std::size_t cut = text.find("\n---\n"); cut != std::string::npos) {
    std::istringstream lines(text.substr(0, cut));
    for (std::string line; std::getline(lines, line);) overrides.push_back(line);
    yaml_at = cut + 5;
  }
  const std::string path = fuzz::InputFile(data + yaml_at, size - yaml_at, "scenario.yaml");
  fuzz::Refusing([&] {
    scenarios::LoadScenario(
        path, overrides,
        {{"random", "tsp", "plsa", "plsa_direct", "expected_time", "ground_truth", "frontier"}});
  });
  return 0;
}
