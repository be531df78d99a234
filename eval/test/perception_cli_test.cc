// `seekbench train recognizer`, `eval perception`, `bench perception`, `bench completion` and
// `bench arm` as a user runs them.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "eval/test/cli_run.h"

namespace seekbench::eval {
namespace {
namespace fs = std::filesystem;

using Result = testing::CliResult;
using testing::RunCli;
using testing::Slurp;

TEST(PerceptionCliTest, TrainingIsReproducibleAndCached) {
  const std::string dir = ::testing::TempDir() + "/pcli_train";
  fs::remove_all(dir);
  const std::string common =
      "train recognizer --instances 1 --views 2 --width 320 --height 240 --no-homes ";
  const std::string args = common + "--categories mug,book ";
  const Result a = RunCli(args + "--out " + dir + "/a/");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.out.find("2 labels"), std::string::npos) << a.out;
  const Result b = RunCli(args + "--out " + dir + "/b.yml.gz");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(Slurp(dir + "/a/recognizer.yml.gz"), Slurp(dir + "/b.yml.gz"));
  // The same parameters again: up to date, nothing trained.
  const Result c = RunCli(args + "--out " + dir + "/a/ --json");
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("\"cached\":true"), std::string::npos) << c.out;
  const Result bad = RunCli(common + "--categories nosuch --out " + dir + "/x/");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("nosuch"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/x/recognizer.yml.gz"));
}

TEST(PerceptionCliTest, HomesTrainedOnAreKeptOutOfCalibrationAndEvaluation) {
  const std::string dir = ::testing::TempDir() + "/pcli_homes";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scenario = dir + "/homes.yaml";
  std::ofstream(scenario) << "name: pcli_homes\n";
  const std::string train =
      "train recognizer --instances 1 --views 1 --width 320 --height 240 "
      "--home " +
      scenario + " --home-views 1 --json ";
  // Evaluation seeds are refused; nothing is written.
  const Result eval_seeds = RunCli(train + "--home-seeds 99..100 --out " + dir + "/bad/");
  EXPECT_EQ(eval_seeds.code, 2) << eval_seeds.err;
  EXPECT_NE(eval_seeds.err.find("--home-seeds"), std::string::npos) << eval_seeds.err;
  EXPECT_FALSE(fs::exists(dir + "/bad/recognizer.yml.gz"));
  // One home of a training seed adds its objects' views to the catalog's one per category.
  const Result a = RunCli(train + "--home-seeds 120 --out " + dir + "/m/");
  ASSERT_EQ(a.code, 0) << a.err;
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_GT(j["views"].get<int>(), j["labels"].get<int>()) << a.out;
  // That home is neither calibrated nor evaluated on: either would flatter the recognizer.
  const Result fit = RunCli("train calibration --models " + dir + "/m/ --scenario " + scenario +
                            " --seeds 119..120 --views 1 robot.camera.width=320 "
                            "robot.camera.height=240");
  EXPECT_EQ(fit.code, 2) << fit.err;
  EXPECT_NE(fit.err.find("pcli_homes seed 120 is a home the recognizer was trained on"),
            std::string::npos)
      << fit.err;
  EXPECT_FALSE(fs::exists(dir + "/m/recognizer.calibration.yml"));
  const Result other = RunCli("train calibration --models " + dir + "/m/ --scenario " + scenario +
                              " --seeds 121 --views 1 robot.camera.width=320 "
                              "robot.camera.height=240");
  ASSERT_EQ(other.code, 0) << other.err;
  const Result e = RunCli("eval perception " + scenario + " --seeds 120 --views 1 --models " + dir +
                          "/m/ --out " + dir +
                          "/eval robot.camera.width=320 "
                          "robot.camera.height=240");
  EXPECT_EQ(e.code, 2) << e.err;
  EXPECT_NE(e.err.find("eval perception: pcli_homes seed 120"), std::string::npos) << e.err;
}

TEST(PerceptionCliTest, CalibrationIsFittedOnTrainingHomesCachedAndRequired) {
  const std::string dir = ::testing::TempDir() + "/pcli_calibration";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(testing::kModels, dir + "/recognizer.yml.gz");
  const std::string scenario = ::testing::TempDir() + "/pcli_calibration.yaml";
  std::ofstream(scenario) << "name: pcli_calibration\nrobot: {camera: {width: 320, height: 240}}\n";
  // A models folder without its calibration is refused, naming the command that fits it.
  const Result missing = RunCli("eval perception " + scenario + " --seeds 0 --views 1 --models " +
                                dir + "/ --out " + dir + "/eval");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("seekbench train calibration --models"), std::string::npos)
      << missing.err;
  // Evaluation seeds are refused; nothing is written.
  const std::string fit = "train calibration --models " + dir + "/ --scenario " + scenario;
  const Result eval_seeds = RunCli(fit + " --seeds 0..1 --views 1");
  EXPECT_EQ(eval_seeds.code, 2) << eval_seeds.err;
  EXPECT_NE(eval_seeds.err.find("training seeds"), std::string::npos) << eval_seeds.err;
  EXPECT_FALSE(fs::exists(dir + "/recognizer.calibration.yml"));
  const Result a = RunCli(fit + " --seeds 100 --views 1 --json");
  ASSERT_EQ(a.code, 0) << a.err;
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_FALSE(j["cached"].get<bool>());
  EXPECT_GT(j["samples"].get<int>(), 0);
  EXPECT_LE(j["nll_after"].get<double>(), j["nll_before"].get<double>());
  EXPECT_TRUE(fs::exists(dir + "/recognizer.calibration.yml"));
  const Result b = RunCli(fit + " --seeds 100 --views 1 --json");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_TRUE(nlohmann::json::parse(b.out)["cached"].get<bool>()) << b.out;
  // Loaded with its recognizer, the calibration is applied.
  const Result e = RunCli("eval perception " + scenario + " --seeds 0 --views 1 --models " + dir +
                          "/ --out " + dir + "/eval --json");
  ASSERT_EQ(e.code, 0) << e.err;
  const auto je = nlohmann::json::parse(e.out);
  EXPECT_DOUBLE_EQ(je["calibration"]["geometry"].get<double>(), j["geometry"].get<double>());
  // A recognizer trained by other code is refused, naming the commands that retrain it.
  const std::string old_code = dir + "/old_code.yml";
  ASSERT_EQ(
      std::system(("gzip -dc '" + std::string(testing::kModels) +
                   "' | sed 's/, code [0-9a-f]*\"/, code 000000000000\"/' > '" + old_code + "'")
                      .c_str()),
      0);
  const Result stale = RunCli("eval perception " + scenario + " --seeds 0 --views 1 --models " +
                              old_code + " --out " + dir + "/eval");
  EXPECT_EQ(stale.code, 1);
  EXPECT_NE(stale.err.find("trained by code 000000000000"), std::string::npos) << stale.err;
  EXPECT_NE(stale.err.find("seekbench train recognizer --out"), std::string::npos) << stale.err;
  // A calibration fitted for another recognizer is refused.
  std::string text = Slurp(dir + "/recognizer.calibration.yml");
  const std::string key = "recognizer_provenance: \"";
  text.insert(text.find(key) + key.size(), "other ");
  std::ofstream(dir + "/recognizer.calibration.yml") << text;
  const Result other = RunCli("eval perception " + scenario + " --seeds 0 --views 1 --models " +
                              dir + "/ --out " + dir + "/eval");
  EXPECT_EQ(other.code, 1);
  EXPECT_NE(other.err.find("fitted for another recognizer"), std::string::npos) << other.err;
}

TEST(PerceptionCliTest, EvalPerceptionReportsEveryFigure) {
  const std::string out = ::testing::TempDir() + "/pcli_eval";
  fs::remove_all(out);
  const std::string scenario = ::testing::TempDir() + "/pcli_small.yaml";
  std::ofstream(scenario) << "name: pcli\nrobot: {camera: {width: 320, height: 240}}\n";
  const Result r = RunCli("eval perception " + scenario + " --seeds 0 --views 1 --models " +
                          testing::kModels + " --out " + out + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* key :
       {"\"table_recall\"", "\"segmentation_recall\"", "\"mean_iou\"", "\"top1\"", "\"top3\"",
        "\"ece\"", "\"ece_uncalibrated\"", "\"position_error_median_m\"", "\"near\"", "\"all\""}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
  EXPECT_TRUE(fs::exists(out + "/confusion.png"));
  EXPECT_FALSE(cv::imread(out + "/reliability.png").empty());
  // Views were scored: at least one table in view and detected.
  EXPECT_EQ(r.out.find("\"tables_in_view\":0,"), std::string::npos) << r.out;
  const Result bad = RunCli("eval perception " + scenario + " --seeds 0..x --models " +
                            testing::kModels + " --out " + out);
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--seeds"), std::string::npos) << bad.err;
}

TEST(PerceptionCliTest, BenchPerceptionPrintsBothChains) {
  const std::string scenario = ::testing::TempDir() + "/pcli_bench.yaml";
  std::ofstream(scenario) << "name: pcli_bench\nrobot: {camera: {width: 320, height: 240}}\n";
  const Result r = RunCli("bench perception --scenario " + scenario + " --views 1 --models " +
                          testing::kModels + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* key : {"\"plain_pcl_ms_mean\"", "\"pipeline_ms_mean\"", "\"speedup\"",
                          "\"plain_pcl_recall\"", "\"pipeline_recall\""}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
}

TEST(PerceptionCliTest, BenchCompletionMeasuresARoundAndABoxyObject) {
  const std::string sheet = ::testing::TempDir() + "/completion_sheet.png";
  fs::remove(sheet);
  const Result r = RunCli(
      "bench completion --categories soup_can,cereal_box --instances 1 --views 1 --width 320 "
      "--height 240 --json --sheet " +
      sheet);
  ASSERT_EQ(r.code, 0) << r.err;
  // One tile per category completed, from above and from the side.
  const cv::Mat picture = cv::imread(sheet);
  ASSERT_FALSE(picture.empty()) << sheet;
  EXPECT_GT(picture.cols, picture.rows);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("views"), 2);
  ASSERT_EQ(j.at("categories").size(), 2u - j.at("unsegmented").get<int>());
  for (const auto& c : j.at("categories")) {
    EXPECT_EQ(c.at("objects"), 1);
    // A completed surface near the true one, measured in millimetres and milliseconds.
    EXPECT_GT(c.at("error_mm_median").get<double>(), 0.0);
    EXPECT_LT(c.at("error_mm_median").get<double>(), 200.0);
    EXPECT_GT(c.at("coverage_median").get<double>(), 0.0);
    EXPECT_GT(c.at("ms_median").get<double>(), 0.0);
  }
  const Result bad = RunCli("bench completion --categories nosuch --instances 1 --views 1");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("nosuch"), std::string::npos) << bad.err;
}

TEST(PerceptionCliTest, BenchArmPlansAroundWhatTheCameraSawAndCountsContacts) {
  const Result r = RunCli("bench arm --scenes 3 --seed 2024 --width 320 --height 240 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("scenes"), 3);
  ASSERT_EQ(j.at("samples").size(), 3u);
  int feasible = 0;
  for (const auto& s : j.at("samples")) {
    if (!s.at("feasible").get<bool>()) {
      EXPECT_FALSE(s.at("infeasible").get<std::string>().empty());
      continue;
    }
    ++feasible;
    // Planned on an octree of what the camera saw, then run in physics beside the straight line.
    EXPECT_EQ(s.at("status"), "ok");
    EXPECT_GT(s.at("octree_leaves").get<int>(), 0);
    EXPECT_GE(s.at("waypoints").get<int>(), 2);
  }
  EXPECT_EQ(j.at("feasible"), feasible);
  EXPECT_EQ(j.at("planned").at("runs"), feasible);
  EXPECT_EQ(j.at("straight").at("runs"), feasible);
  const Result same = RunCli("bench arm --scenes 3 --seed 2024 --width 320 --height 240 --json");
  const auto k = nlohmann::json::parse(same.out);
  EXPECT_EQ(k.at("samples").size(), j.at("samples").size());
  for (std::size_t i = 0; i < k.at("samples").size(); ++i) {
    EXPECT_EQ(k.at("samples")[i].at("planned_contacts"), j.at("samples")[i].at("planned_contacts"));
    EXPECT_EQ(k.at("samples")[i].at("waypoints"), j.at("samples")[i].at("waypoints"));
  }
  const Result bad = RunCli("bench arm --planner NoSuch");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("NoSuch"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace seekbench::eval
