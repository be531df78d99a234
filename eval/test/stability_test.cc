// Scene validity under physics over many seeds: every object of every generated home rests
// where the generator put it after 1 s with every object a free body.

#include <gtest/gtest.h>

#include "eval/episode/episode.h"
#include "eval/episode/load.h"
#include "eval/test/test_paths.h"

namespace seekbench::eval {
namespace {

// 200 procedural homes and 40 of each thesis layout, in shards ctest runs side by side.
struct Shard {
  const char* scenario;
  int first, count;
};

class StabilityTest : public ::testing::TestWithParam<Shard> {};

TEST_P(StabilityTest, EveryObjectRestsWhereItWasPut) {
  const Shard& s = GetParam();
  const scenarios::Scenario scenario =
      LoadScenarioFile(std::string(testing::kSourceDir) + "/scenarios/" + s.scenario, {});
  for (int seed = s.first; seed < s.first + s.count; ++seed) {
    const scenes::SceneSpec spec = EpisodeScene(scenario, seed);
    EXPECT_EQ(UnstableObject(spec, 1.0, scenario.sim.timestep_s), "")
        << s.scenario << " seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Homes, StabilityTest,
                         ::testing::Values(Shard{"procedural/homes.yaml", 0, 50},
                                           Shard{"procedural/homes.yaml", 50, 50},
                                           Shard{"procedural/homes.yaml", 100, 50},
                                           Shard{"procedural/homes.yaml", 150, 50},
                                           Shard{"thesis/ch9_policies.yaml", 0, 40},
                                           Shard{"thesis/ch8_apartment.yaml", 0, 40}),
                         [](const auto& info) {
                           std::string name = std::string(info.param.scenario) + "_" +
                                              std::to_string(info.param.first);
                           for (char& c : name)
                             c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

}  // namespace
}  // namespace seekbench::eval
