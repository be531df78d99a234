// The home prior (scenes/data/home_prior.yaml's format).
#include "eval/fuzz/fuzz_input.h"
#include "scenes/home_prior.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace seekbench;
  const std::string path = fuzz::InputFile(data, size, "home_prior.yaml");
  fuzz::Refusing([&] { scenes::HomePrior::Load(path); });
  return 0;
}
