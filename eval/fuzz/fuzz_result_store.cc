// A result store (results.sqlite): opened (which migrates an older schema) and read whole.
#include <filesystem>

#include "eval/fuzz/fuzz_input.h"
#include "eval/store/result_store.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace seekbench;
  const std::string path = fuzz::InputFile(data, size, "results.sqlite");
  std::filesystem::remove(path + "-wal");
  std::filesystem::remove(path + "-shm");
  fuzz::Refusing([&] {
    const eval::ResultStore store = eval::ResultStore::Open(path);
    store.AllRows();
    store.Episodes();
  });
  return 0;
}
