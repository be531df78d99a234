#pragma once
// Runs the seekbench binary as a user would, capturing exit code, stdout and stderr.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "eval/test/test_paths.h"

namespace seekbench::eval::testing {

struct CliResult {
  int code;
  std::string out, err;
};

inline std::string Slurp(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

/// Output files are named per test: ctest runs the tests of a file in parallel processes.
inline CliResult RunCli(const std::string& args) {
  const std::string dir = ::testing::TempDir();
  std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  for (char& c : test) c = c == '/' ? '_' : c;  // a parameterized test's name holds one
  const std::string out = dir + "/cli_" + test + ".stdout", err = dir + "/cli_" + test + ".stderr";
  const std::string cmd = std::string(kSeekbench) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, Slurp(out), Slurp(err)};
}

}  // namespace seekbench::eval::testing
