#pragma once
// What the fuzz targets share: the input as a file (every reader reads files), and the line
// between a refusal (an exception of bad input: the reader did its job) and a crash.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <typeinfo>

namespace seekbench::fuzz {

/// `data` written to a file of this process named `name` (its extension is what some readers
/// go by), in the temporary folder; the same path each call.
inline std::string InputFile(const std::uint8_t* data, std::size_t size, const std::string& name) {
  static const std::string dir = [] {
    const std::string d = std::filesystem::temp_directory_path().string() + "/seekbench_fuzz_" +
                          std::to_string(getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::string path = dir + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

/// Runs `read`; a refusal of bad input (ConfigError, std::runtime_error, std::invalid_argument,
/// std::out_of_range, a library's own exception) is the reader doing its job. A plain
/// std::logic_error is a broken invariant (SEEKBENCH_DEMAND) and, like any crash, ends the run.
template <class Read>
void Refusing(Read read) {
  try {
    read();
  } catch (const std::logic_error& e) {
    if (typeid(e) == typeid(std::logic_error)) throw;
  } catch (const std::exception&) {
  }
}

}  // namespace seekbench::fuzz
