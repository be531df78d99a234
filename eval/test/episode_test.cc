#include "eval/episode.h"

#include <gtest/gtest.h>

#include <fstream>

#include "eval/judge.h"
#include "eval/load.h"
#include "eval/test/test_paths.h"

namespace seekbench::eval {
namespace {

scenarios::Scenario Small() {
  const std::string path = ::testing::TempDir() + "/small_episode_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                           ".yaml";
  std::ofstream(path) << "name: small\nrobot: {camera: {width: 320, height: 240}}\n"
                         "queries: {count: 2}\nsim: {settle_s: 0.5}\n";
  return LoadScenarioFile(path, {});
}

TEST(EpisodeTest, SameSeedSameRowsAndTrajectory) {
  const auto models = perception::ObjectModelDb::LoadYaml(testing::kModels);
  const scenarios::Scenario s = Small();
  const EpisodeTrace a = RunEpisode(s, 3, "random", models);
  const EpisodeTrace b = RunEpisode(s, 3, "random", models);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  EXPECT_EQ(a.trajectory_hash, b.trajectory_hash);
  const auto ra = Score(a, {}), rb = Score(b, {});
  ASSERT_EQ(ra.size(), 2u);
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(ra[i].status, rb[i].status);
    EXPECT_EQ(ra[i].failure_reason, rb[i].failure_reason);
    EXPECT_EQ(ra[i].first_correct, rb[i].first_correct);
    EXPECT_EQ(ra[i].time_to_container_s, rb[i].time_to_container_s);
    EXPECT_EQ(ra[i].path_length_m, rb[i].path_length_m);
    EXPECT_EQ(ra[i].trajectory_hash, rb[i].trajectory_hash);
  }
  // A different seed is a different home and a different path.
  EXPECT_NE(RunEpisode(s, 4, "random", models).trajectory_hash, a.trajectory_hash);
}

TEST(EpisodeTest, GroundTruthGoesFirstToTheRightTableAndIsFlagged) {
  const auto models = perception::ObjectModelDb::LoadYaml(testing::kModels);
  const EpisodeTrace t = RunEpisode(Small(), 1, "ground_truth", models);
  const auto rows = Score(t, {});
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& r : rows) {
    EXPECT_TRUE(r.first_correct);
    EXPECT_EQ(r.privileges, "ground_truth_container");
    EXPECT_EQ(r.status, "success") << r.failure_reason;
    EXPECT_EQ(r.containers_visited, 1);
  }
}

TEST(EpisodeTest, HonestPoliciesCarryNoPrivilegesAndSearchUntilFound) {
  const auto models = perception::ObjectModelDb::LoadYaml(testing::kModels);
  const EpisodeTrace trace = RunEpisode(Small(), 2, "tsp", models);
  // The agent's world model holds what it recognized, on which table.
  EXPECT_NE(trace.world_model.ToJson().find("{\"kind\": \"on\", \"from\": "), std::string::npos)
      << trace.world_model.ToJson();
  EXPECT_NE(trace.world_model.ToJson().find("\"name\": \"sought\""), std::string::npos);
  const auto rows = Score(trace, {});
  for (const auto& r : rows) {
    EXPECT_TRUE(r.privileges.empty());
    EXPECT_GE(r.containers_visited, 1);
    EXPECT_GT(r.path_length_m, 0.0);
  }
}

TEST(EpisodeTest, ScanMatchingHoldsTheEstimateWhereOdometryDrifts) {
  // Drift of 0.03 rad per metre driven: after a few metres odometry is decimetres off; the
  // agent's estimate, corrected against the walls by the base laser, stays within centimetres.
  const std::string path = ::testing::TempDir() + "/drift_episode.yaml";
  std::ofstream(path) << "name: drift\nrobot: {camera: {width: 320, height: 240}, "
                         "odometry: {drift_yaw_per_m: 0.03}}\n"
                         "queries: {count: 2, start: continue}\nsim: {settle_s: 0.5}\n";
  const auto models = perception::ObjectModelDb::LoadYaml(testing::kModels);
  const EpisodeTrace t = RunEpisode(LoadScenarioFile(path, {}), 2, "tsp", models);
  double odometry = 0, estimate = 0;
  for (const auto& s : t.trajectory) {
    odometry = std::max(odometry, (s.truth.position() - s.odometry.position()).norm());
    estimate = std::max(estimate, (s.truth.position() - s.estimate.position()).norm());
  }
  EXPECT_GT(odometry, 0.15);
  EXPECT_LT(estimate, 0.05);
}

}  // namespace
}  // namespace seekbench::eval
