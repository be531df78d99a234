// The object catalog (scenes/data/catalog.yaml's format).
#include "eval/fuzz/fuzz_input.h"
#include "scenes/catalog.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace seekbench;
  const std::string path = fuzz::InputFile(data, size, "catalog.yaml");
  fuzz::Refusing([&] { scenes::LoadCatalog(path); });
  return 0;
}
