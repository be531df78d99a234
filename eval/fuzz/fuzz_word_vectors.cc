// The memory-mapped word-vector file (models/word_vectors.sbwv), opened and queried.
#include "eval/fuzz/fuzz_input.h"
#include "perception/word_vectors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace seekbench;
  const std::string path = fuzz::InputFile(data, size, "word_vectors.sbwv");
  fuzz::Refusing([&] {
    const perception::WordVectors v = perception::WordVectors::Open(path);
    for (int i = 0; i < v.size() && i < 64; ++i) v.Vector(v.Word(i));
    const perception::Embedding e = v.Phrase("a cup of coffee");
    if (e.vector.size() == v.dimensions()) v.Nearest(e.vector, 3);
  });
  return 0;
}
