// A suite file; the scenarios it names are read from the folder of the input (the corpus gives
// none, so a name is either missing or another fuzzed file).
#include "eval/fuzz/fuzz_input.h"
#include "scenarios/suite.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace seekbench;
  const std::string path = fuzz::InputFile(data, size, "suite.yaml");
  fuzz::Refusing([&] {
    scenarios::LoadSuite(path, {}, [](const std::string& p, const std::vector<std::string>& o) {
      return scenarios::LoadScenario(p, o, {{"random", "tsp", "plsa", "ground_truth"}});
    });
  });
  return 0;
}
