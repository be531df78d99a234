#pragma once
// Runs the seekbench binary as a user would, capturing exit code, stdout and stderr.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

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

/// Every stored row of the results folder `out` without the wall-clock column, sorted: what
/// must not depend on how the suite was run.
inline std::string Rows(const std::string& out) {
  const CliResult r = RunCli("export " + out + " --format jsonl");
  EXPECT_EQ(r.code, 0) << r.err;
  std::vector<std::string> lines;
  std::stringstream ss(r.out);
  static const std::regex kWall(R"("wall_time_s":[^,]+,)");
  for (std::string line; std::getline(ss, line);)
    lines.push_back(std::regex_replace(line, kWall, ""));
  std::sort(lines.begin(), lines.end());
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  return all;
}

}  // namespace seekbench::eval::testing
