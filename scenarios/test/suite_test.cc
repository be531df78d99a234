#include "scenarios/suite.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace seekbench::scenarios {
namespace {

Scenario Load(const std::string& path, const std::vector<std::string>& overrides) {
  return LoadScenario(path, overrides, {{"random", "tsp", "ground_truth"}});
}

std::string Dir() {
  const std::string d = ::testing::TempDir() + "/suite_unit";
  std::filesystem::create_directories(d + "/sub");
  std::ofstream(d + "/sub/a.yaml") << "name: a\nseeds: 0..9\nqueries: {count: 2}\n";
  std::ofstream(d + "/sub/b.yaml") << "name: b\n";
  return d;
}

std::string ErrorOf(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    LoadSuite(path, overrides, Load);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SuiteTest, ExpandsScenariosTimesTheSweepGrid) {
  const std::string d = Dir();
  std::ofstream(d + "/s.yaml")
      << "suite: grid\nscenarios:\n  - sub/a.yaml\n  - {file: sub/b.yaml, overrides: "
         "{queries.count: 3}}\nseeds: 4..5\npolicies: [tsp, random]\nsweep:\n"
         "  scene.misplaced_rate: [0, 0.25]\n  queries.start: [random, home]\n"
         "episode: {timeout_s: 60, memory_mb: 512}\n";
  EXPECT_TRUE(IsSuiteFile(d + "/s.yaml"));
  EXPECT_FALSE(IsSuiteFile(d + "/sub/a.yaml"));
  const Suite s = LoadSuite(d + "/s.yaml", {"queries.timeout_s=50"}, Load);
  EXPECT_EQ(s.name, "grid");
  ASSERT_EQ(s.variants.size(), 8u);  // 2 scenarios x 2 x 2
  EXPECT_EQ(s.variants[0].id, "a~misplaced_rate=0~start=random");
  EXPECT_EQ(s.variants[1].id, "a~misplaced_rate=0~start=home");
  EXPECT_EQ(s.variants[3].id, "a~misplaced_rate=0.25~start=home");
  EXPECT_EQ(s.variants[4].id, "b~misplaced_rate=0~start=random");
  EXPECT_EQ(s.variants[3].ParamsJson(), R"({"scene.misplaced_rate":0.25,"queries.start":"home"})");
  EXPECT_DOUBLE_EQ(s.variants[3].scenario.scene.misplaced_rate, 0.25);
  EXPECT_EQ(s.variants[3].scenario.queries.start, QueryStart::kHome);
  EXPECT_EQ(s.variants[0].scenario.queries.count, 2);
  EXPECT_EQ(s.variants[4].scenario.queries.count, 3);  // the entry's override
  for (const auto& v : s.variants) {
    EXPECT_EQ(v.scenario.seeds.first, 4);
    EXPECT_EQ(v.scenario.seeds.last, 5);
    EXPECT_EQ(v.scenario.policies, (std::vector<std::string>{"tsp", "random"}));
    EXPECT_DOUBLE_EQ(v.scenario.queries.timeout_s, 50.0);  // the command line's, everywhere
  }
  EXPECT_DOUBLE_EQ(s.limits.timeout_s, 60.0);
  EXPECT_DOUBLE_EQ(s.limits.memory_mb, 512.0);
  // Different sweep points are different scenarios (their own hash), the same seeds.
  EXPECT_NE(ScenarioHash(s.variants[0].scenario), ScenarioHash(s.variants[2].scenario));
  const std::string resolved = ResolvedSuiteYaml(s);
  EXPECT_NE(resolved.find("id: a~misplaced_rate=0.25~start=home"), std::string::npos);
  // A scenario file is a one-scenario suite.
  const Suite one = SuiteOfScenario(Load(d + "/sub/a.yaml", {}));
  EXPECT_EQ(one.name, "a");
  ASSERT_EQ(one.variants.size(), 1u);
  EXPECT_EQ(one.variants[0].id, "a");
  EXPECT_EQ(one.variants[0].ParamsJson(), "");
}

TEST(SuiteTest, AnEntrysOwnSeedsAndPoliciesWinOverTheSuites) {
  const std::string d = Dir();
  std::ofstream(d + "/own.yaml")
      << "suite: own\nscenarios:\n  - sub/a.yaml\n  - {file: sub/b.yaml, overrides: "
         "{seeds: 1..1, policies: [ground_truth]}}\nseeds: 4..5\npolicies: [tsp, random]\n";
  const Suite s = LoadSuite(d + "/own.yaml", {}, Load);
  ASSERT_EQ(s.variants.size(), 2u);
  EXPECT_EQ(s.variants[0].scenario.seeds.first, 4);
  EXPECT_EQ(s.variants[0].scenario.policies, (std::vector<std::string>{"tsp", "random"}));
  EXPECT_EQ(s.variants[1].scenario.seeds.first, 1);
  EXPECT_EQ(s.variants[1].scenario.seeds.last, 1);
  EXPECT_EQ(s.variants[1].scenario.policies, (std::vector<std::string>{"ground_truth"}));
}

TEST(SuiteTest, ASweptListNamesItsVariantsWithoutBrackets) {
  const std::string d = Dir();
  std::ofstream(d + "/ablation.yaml")
      << "suite: ablation\nscenarios: [sub/b.yaml]\nsweep:\n"
         "  privileges: [[], [target_table], [perception, localization]]\n";
  const Suite s = LoadSuite(d + "/ablation.yaml", {}, Load);
  ASSERT_EQ(s.variants.size(), 3u);
  EXPECT_EQ(s.variants[0].id, "b~privileges=none");
  EXPECT_EQ(s.variants[1].id, "b~privileges=target_table");
  EXPECT_EQ(s.variants[2].id, "b~privileges=perception,localization");
  EXPECT_TRUE(s.variants[0].scenario.privileges.empty());
  EXPECT_EQ(s.variants[2].scenario.privileges,
            (std::vector<planning::Privilege>{planning::Privilege::kPerception,
                                              planning::Privilege::kLocalization}));
}

TEST(SuiteTest, BadSuitesNameFileLineAndKey) {
  const std::string d = Dir();
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(d + "/" + name) << text;
    return d + "/" + name;
  };
  EXPECT_NE(ErrorOf(write("m.yaml", "suite: m\nscenarios: [sub/a.yaml, sub/zz.yaml]\n"))
                .find("m.yaml:2: key 'scenarios[1]': expected a scenario file that exists"),
            std::string::npos);
  EXPECT_NE(ErrorOf(write("k.yaml",
                          "suite: k\nscenarios: [sub/a.yaml]\nsweep:\n"
                          "  queries.cont: [1, 2]\n"))
                .find("k.yaml:4: key 'sweep.queries.cont' (value 1)"),
            std::string::npos)
      << ErrorOf(d + "/k.yaml");
  EXPECT_NE(ErrorOf(write("r.yaml",
                          "suite: r\nscenarios: [sub/a.yaml]\nsweep:\n"
                          "  queries.count: [1, 99]\n"))
                .find("r.yaml:4: key 'sweep.queries.count' (value 99)"),
            std::string::npos)
      << ErrorOf(d + "/r.yaml");
  EXPECT_NE(ErrorOf(write("d.yaml", "suite: d\nscenarios: [sub/a.yaml, sub/a.yaml]\n"))
                .find("two variants are both 'a'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(write("e.yaml", "suite: e\nscenarios: []\n")).find("e.yaml:2: key 'scenarios'"),
            std::string::npos)
      << ErrorOf(d + "/e.yaml");
  EXPECT_NE(ErrorOf(write("u.yaml", "suite: u\nscenarios: [sub/a.yaml]\nworkers: 3\n"))
                .find("u.yaml:3: key 'workers': unknown key"),
            std::string::npos)
      << ErrorOf(d + "/u.yaml");
  EXPECT_NE(ErrorOf(write("c.yaml",
                          "suite: c\nscenarios: [sub/a.yaml]\nsweep:\n"
                          "  queries.count: [1, 2]\n"),
                    {"queries.count=3"})
                .find("sets the swept key 'queries.count'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(write("n.yaml", "scenarios: [sub/a.yaml]\n")).find("key 'suite'"),
            std::string::npos)
      << ErrorOf(d + "/n.yaml");
}

TEST(SuiteTest, EveryShippedScenarioAndSuiteLoads) {
  // What a user runs first must not fail on its own files.
  const auto load_any = [](const std::string& path, const std::vector<std::string>& overrides) {
    return LoadScenario(
        path, overrides,
        {{"random", "tsp", "frontier", "plsa", "plsa_direct", "expected_time", "ground_truth"}});
  };
  int scenarios = 0, suites = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(SEEKBENCH_SCENARIOS_DIR)) {
    const std::string path = entry.path().string();
    if (entry.path().extension() != ".yaml" || path.find("/test/") != std::string::npos) continue;
    if (path.find("/suites/") != std::string::npos) {
      EXPECT_NO_THROW(LoadSuite(path, {}, load_any)) << path;
      ++suites;
    } else {
      EXPECT_NO_THROW(load_any(path, {})) << path;
      ++scenarios;
    }
  }
  EXPECT_GE(scenarios, 5);
  EXPECT_GE(suites, 3);
}

}  // namespace
}  // namespace seekbench::scenarios
