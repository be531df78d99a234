// An episode's replay log (episodes/<id>.replay), read as video and the viewer read it.
#include "eval/fuzz/fuzz_input.h"
#include "eval/replay/replay_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace seekbench;
  const std::string path = fuzz::InputFile(data, size, "episode.replay");
  fuzz::Refusing([&] { eval::ReadReplayLog(path); });
  return 0;
}
