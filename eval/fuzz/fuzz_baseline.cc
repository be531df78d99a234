// A regression baseline (baselines/*.json).
#include "eval/fuzz/fuzz_input.h"
#include "eval/stats/regress.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace seekbench;
  const std::string path = fuzz::InputFile(data, size, "baseline.json");
  fuzz::Refusing([&] { eval::LoadBaseline(path); });
  return 0;
}
