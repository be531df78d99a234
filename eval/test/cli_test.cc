// The seekbench binary as a user runs it: help, bad input, a small run, resume, JSON.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "eval/test/cli_run.h"

namespace seekbench::eval {
namespace {
namespace fs = std::filesystem;

using Result = testing::CliResult;
using testing::RunCli;
using testing::Slurp;

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(CliTest, HelpExplainsEveryVerb) {
  for (const char* verb : {"",
                           "run",
                           "render",
                           "train recognizer",
                           "train calibration",
                           "bench sim",
                           "bench scenes",
                           "scene preview",
                           "scene stats",
                           "catalog list",
                           "catalog render",
                           "eval perception",
                           "bench perception",
                           "semantics convert",
                           "semantics nearest",
                           "semantics similarity",
                           "semantics parse",
                           "semantics temperature",
                           "suite run",
                           "report",
                           "export",
                           "merge",
                           "regress",
                           "compare",
                           "slurm",
                           "video",
                           "bench suite"}) {
    const Result r = RunCli(std::string(verb) + " --help");
    EXPECT_EQ(r.code, 0) << verb;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << verb;
  }
  const Result run = RunCli("run --help");
  for (const char* opt : {"--seeds", "--policies", "--out", "--json", "overrides"}) {
    EXPECT_NE(run.out.find(opt), std::string::npos) << opt;
  }
}

TEST(CliTest, BadInputFailsClearlyAndWritesNothing) {
  const std::string out = ::testing::TempDir() + "/cli_bad_out";
  fs::remove_all(out);
  const std::string models = std::string(" --models ") + testing::kModels + " --out " + out;
  struct Case {
    std::string file, expect;
  };
  const Case cases[] = {
      {Write("cli_unknown.yaml", "name: x\nqueries:\n  cont: 3\n"),
       "cli_unknown.yaml:3: key 'queries.cont': unknown key"},
      {Write("cli_policy.yaml", "name: x\npolicies: [random, oracle9]\n"),
       "cli_policy.yaml:2: key 'policies'"},
      {Write("cli_range.yaml", "name: x\nrobot: {camera: {width: 5}}\n"),
       "key 'robot.camera.width'"},
      {Write("cli_syntax.yaml", "name: x\n  bad: [\n"), "cli_syntax.yaml:"},
  };
  for (const auto& c : cases) {
    const Result r = RunCli("run " + c.file + models);
    EXPECT_EQ(r.code, 2) << c.file << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.file;
  }
  const Result missing = RunCli("run /no/such.yaml" + models);
  EXPECT_NE(missing.code, 0);
  EXPECT_FALSE(fs::exists(out));
  const Result bad_override =
      RunCli("run " + Write("cli_ok.yaml", "name: x\n") + " queries.count=0" + models);
  EXPECT_EQ(bad_override.code, 2);
  EXPECT_NE(bad_override.err.find("queries.count"), std::string::npos);
  const Result bad_policy =
      RunCli("run " + Write("cli_ok2.yaml", "name: x\n") + " --policies tsp,nope" + models);
  EXPECT_EQ(bad_policy.code, 2);
  EXPECT_NE(bad_policy.err.find("nope"), std::string::npos);
  const Result no_models = RunCli("run " + Write("cli_ok3.yaml", "name: x\n") +
                                  " --models /no/recognizer.yml.gz --out " + out);
  EXPECT_EQ(no_models.code, 1);
  EXPECT_NE(no_models.err.find("seekbench train recognizer"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliSemanticsTest, ParseNearestSimilarityAndMissingVectors) {
  const std::string vectors = std::string(" --vectors ") + SEEKBENCH_TEST_WORD_VECTORS;
  const Result parse =
      RunCli("semantics parse \"get me a toy that is not a ball\" --json" + vectors);
  EXPECT_EQ(parse.code, 0) << parse.err;
  EXPECT_NE(parse.out.find("\"positive\":[\"toy\"]"), std::string::npos) << parse.out;
  EXPECT_NE(parse.out.find("\"negative\":[\"ball\"]"), std::string::npos) << parse.out;
  EXPECT_NE(parse.out.find("\"label\":\"toy_"), std::string::npos) << parse.out;
  const Result near = RunCli("semantics nearest hammer zxqv -k 3 --json" + vectors);
  EXPECT_EQ(near.code, 0) << near.err;
  EXPECT_NE(near.out.find("\"unknown\":[\"zxqv\"]"), std::string::npos) << near.out;
  const Result sim = RunCli("semantics similarity mug zxqv" + vectors);
  EXPECT_EQ(sim.code, 1);  // undefined, said so
  EXPECT_NE(sim.out.find("undefined"), std::string::npos) << sim.out;
  // A semantic policy without word vectors next to the recognizer: a clear error, no output.
  const std::string dir = ::testing::TempDir() + "/cli_models_without_words/";
  fs::create_directories(dir);
  fs::copy_file(testing::kModels, dir + "recognizer.yml.gz", fs::copy_options::overwrite_existing);
  fs::copy_file(testing::ModelsCalibration(), dir + "recognizer.calibration.yml",
                fs::copy_options::overwrite_existing);
  const std::string out = ::testing::TempDir() + "/cli_plsa_out";
  fs::remove_all(out);
  const Result no_words = RunCli("run " + Write("cli_plsa.yaml", "name: x\n") +
                                 " --policies plsa --models " + dir + " --out " + out);
  EXPECT_EQ(no_words.code, 1);
  EXPECT_NE(no_words.err.find("semantics convert"), std::string::npos) << no_words.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliTest, RunWritesStoreReportPicturesAndResumes) {
  const std::string out = ::testing::TempDir() + "/cli_run_out";
  fs::remove_all(out);
  const std::string scenario =
      Write("cli_small.yaml",
            "name: cli_small\nrobot: {camera: {width: 320, height: 240}}\nqueries: {count: 1}\n");
  const std::string args = "run " + scenario +
                           " --seeds 0..1 --policies tsp,ground_truth --json --models " +
                           testing::kModels + " --out " + out;
  const Result r = RunCli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* key :
       {R"("suite":"cli_small")", R"("policy":"tsp")", R"("policy":"ground_truth")",
        R"("success_rate_ci95":[)", R"("p_first_correct":)", R"("mean_time_to_container_s":)",
        R"("mean_path_length_m":)", R"("episodes":2)"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
  EXPECT_EQ(r.out.find("seekbench:"), std::string::npos) << "logs must go to stderr";
  EXPECT_TRUE(fs::exists(out + "/results.sqlite"));
  EXPECT_TRUE(fs::exists(out + "/report.md"));
  EXPECT_TRUE(fs::exists(out + "/episodes/cli_small/tsp_seed1.png"));
  EXPECT_TRUE(fs::exists(out + "/episodes/cli_small/tsp_seed1.timeline.txt"));
  EXPECT_TRUE(fs::exists(out + "/episodes/cli_small/tsp_seed1.world.json"));
  EXPECT_TRUE(fs::exists(out + "/episodes/cli_small/tsp_seed1.world.png"));
  EXPECT_TRUE(fs::exists(out + "/suite.resolved.yaml"));
  EXPECT_TRUE(fs::exists(out + "/resolved/cli_small.yaml"));
  // A second run finds everything stored and runs nothing, with the same summary.
  const Result again = RunCli(args);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("4 episodes already in"), std::string::npos) << again.err;
  EXPECT_EQ(again.out, r.out);
  // The folder against itself, query by query: the same outcomes.
  const Result same = RunCli("compare " + out + " " + out + " --json");
  ASSERT_EQ(same.code, 0) << same.err;
  for (const char* key : {R"("policy":"tsp")", R"("policy":"ground_truth")", R"("pairs":2)",
                          R"("gained":0,"lost":0)", R"("p_value":1)"}) {
    EXPECT_NE(same.out.find(key), std::string::npos) << key << " in " << same.out;
  }
  const Result not_results = RunCli("compare " + out + " " + ::testing::TempDir());
  EXPECT_EQ(not_results.code, 2);
}

TEST(CliTest, RenderStillWithoutDisplay) {
  const std::string png = ::testing::TempDir() + "/cli_frame.png";
  fs::remove(png);
  const Result r = RunCli("render " + std::string(testing::kSourceDir) +
                          "/scenarios/thesis/ch9_policies.yaml --seed 2 --camera overview --width "
                          "320 --height 240 --out " +
                          png);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(fs::file_size(png), 5000u);
}

TEST(CliTest, RenderVideoOfAnEpisode) {
  const std::string mp4 = ::testing::TempDir() + "/cli_video.mp4";
  fs::remove(mp4);
  const Result r = RunCli(
      "render " + std::string(testing::kSourceDir) +
      "/scenarios/thesis/ch9_policies.yaml robot.camera.width=320 robot.camera.height=240 --seed 0 "
      "--camera head --width 160 --height 120 --seconds 2 --fps 5 --video " +
      mp4 + " --models " + testing::kModels);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("10 frames"), std::string::npos) << r.err;
  EXPECT_GT(fs::file_size(mp4), 1000u);
}

}  // namespace
}  // namespace seekbench::eval

namespace seekbench::eval {
namespace {

using testing::Slurp;

TEST(CliSceneTest, PreviewIsDeterministicAndComplete) {
  const std::string scenario =
      std::string(testing::kSourceDir) + "/scenarios/procedural/homes.yaml";
  const std::string a = ::testing::TempDir() + "/preview_a",
                    b = ::testing::TempDir() + "/preview_b";
  ASSERT_EQ(RunCli("scene preview " + scenario + " --seed 5 --out " + a).code, 0);
  ASSERT_EQ(RunCli("scene preview " + scenario + " --seed 5 --out " + b).code, 0);
  for (const char* f : {"/topdown.png", "/view.png", "/scene.json", "/scene.xml"}) {
    EXPECT_TRUE(fs::exists(a + f)) << f;
  }
  EXPECT_EQ(Slurp(a + "/scene.json"), Slurp(b + "/scene.json"));
  EXPECT_EQ(Slurp(a + "/scene.xml"), Slurp(b + "/scene.xml"));
  EXPECT_NE(Slurp(a + "/scene.json").find("\"furniture\": ["), std::string::npos);
}

TEST(CliSceneTest, StatsAndCatalog) {
  const Result stats = RunCli("scene stats " + std::string(testing::kSourceDir) +
                              "/scenarios/thesis/ch8_apartment.yaml --seed 1 --json");
  ASSERT_EQ(stats.code, 0) << stats.err;
  for (const char* key : {"\"rooms\":7", "\"by_room_type\":{", "\"entrance\":1",
                          "\"by_container\":{", "\"misplaced\":"}) {
    EXPECT_NE(stats.out.find(key), std::string::npos) << key << " in " << stats.out;
  }
  const Result list = RunCli("catalog list --json");
  ASSERT_EQ(list.code, 0);
  EXPECT_NE(list.out.find("{\"name\":\"mug\",\"category\":\"tableware\""), std::string::npos);
  EXPECT_NE(list.out.find("\"cup\""), std::string::npos);
  const std::string out = ::testing::TempDir() + "/catalog_mug";
  ASSERT_EQ(RunCli("catalog render mug --views 2 --out " + out).code, 0);
  EXPECT_TRUE(fs::exists(out + "/mug_0_1.png"));
  const Result unknown = RunCli("catalog render unicorn --out " + out);
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown object category 'unicorn'"), std::string::npos);
}

}  // namespace
}  // namespace seekbench::eval
