// The agent boundary (DESIGN.md): perception/ and planning/ never see the simulator or the
// ground-truth scene. CMake enforces the link side at configure time; this checks sources.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "eval/test/test_paths.h"

namespace {

TEST(AgentBoundaryTest, PerceptionAndPlanningIncludeNoSimulatorOrScene) {
  const std::regex forbidden(
      R"(#include\s*[<"](mujoco/|sim/|scenes/|eval/)|\bmj(Model|Data)\b|\bmj_(step|ray|forward)\b)");
  int files = 0;
  for (const char* dir : {"perception", "planning"}) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(
             std::filesystem::path(seekbench::eval::testing::kSourceDir) / dir)) {
      if (!e.is_regular_file()) continue;
      const auto ext = e.path().extension();
      if (ext != ".h" && ext != ".cc") continue;
      ++files;
      std::ifstream is(e.path());
      std::string line;
      for (int n = 1; std::getline(is, line); ++n) {
        EXPECT_FALSE(std::regex_search(line, forbidden)) << e.path() << ":" << n << ": " << line;
      }
    }
  }
  EXPECT_GT(files, 10);
}

}  // namespace
