// Without libFuzzer (the default build): each input file named, or each file of each folder
// named, run once through the target. ctest runs every target over its corpus this way.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    if (fs::is_directory(argv[i])) {
      for (const auto& f : fs::directory_iterator(argv[i]))
        if (f.is_regular_file()) inputs.push_back(f.path().string());
    } else {
      inputs.push_back(argv[i]);
    }
  }
  std::sort(inputs.begin(), inputs.end());
  if (inputs.empty()) {
    std::fprintf(stderr, "usage: %s INPUT_OR_FOLDER...: no inputs given\n", argv[0]);
    return 2;
  }
  for (const std::string& path : inputs) {
    std::ifstream is(path, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(is)),
                                  std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%zu inputs ran without a crash\n", inputs.size());
  return 0;
}
