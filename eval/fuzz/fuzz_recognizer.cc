// The recognizer file (models/recognizer.yml.gz's format, here uncompressed YAML).
#include "eval/fuzz/fuzz_input.h"
#include "perception/recognizer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace seekbench;
  const std::string path = fuzz::InputFile(data, size, "recognizer.yml");
  fuzz::Refusing([&] { perception::Recognizer::Load(path); });
  return 0;
}
