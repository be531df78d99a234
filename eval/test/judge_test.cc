#include "eval/judge.h"

#include <gtest/gtest.h>

namespace seekbench::eval {
namespace {

// Two tables; the robot drives to A (miss, 2 s inspection), then B where the target is.
EpisodeTrace Trace(const Eigen::Vector3d& reported) {
  EpisodeTrace t;
  scenes::Table a, b;
  a.name = "A";
  a.pose = Pose2{0, 0, 0};
  b.name = "B";
  b.pose = Pose2{5, 0, 0};
  t.spec.tables = {a, b};
  auto sample = [&](double s, double x) {
    t.trajectory.push_back({s, 0, Pose2{x, -1.0, 0}, Pose2{x, -1.0, 0}, Pose2{x, -1.0, 0}});
  };
  for (int i = 0; i <= 100; ++i) sample(0.1 * i, 0.05 * i);  // 0..5 m in 10 s
  using E = planning::AgentEvent;
  t.events = {E{0.0, "query", -1, "mug", {}},      E{1.0, "arrived", 0, "", {}},
              E{3.0, "inspected", 0, "", {}},      E{3.0, "miss", 0, "", {}},
              E{10.0, "arrived", 1, "", {}},       E{11.0, "inspected", 1, "", {}},
              E{11.0, "found", 1, "mug", reported}};
  QueryRecord q;
  q.category = "mug";
  q.target_table = 1;
  q.start_s = 0.0;
  q.end_s = 11.0;
  q.first_event = 0;
  q.end_event = t.events.size();
  q.outcome = "found";
  q.target_position_W = Eigen::Vector3d(5.0, 0.0, 0.75);
  t.queries = {q};
  t.privileges = {"ground_truth_container"};
  return t;
}

TEST(JudgeTest, ScoresArrivalTimeWithoutInspectionAndPath) {
  const auto rows = Score(Trace({5.05, 0.0, 0.8}), JudgeParams{});
  ASSERT_EQ(rows.size(), 1u);
  const ResultRow& r = rows[0];
  EXPECT_EQ(r.status, "success");
  EXPECT_FALSE(r.first_correct);
  ASSERT_TRUE(r.time_to_container_s.has_value());
  EXPECT_NEAR(*r.time_to_container_s, 10.0 - 2.0, 1e-9);  // the 2 s at table A excluded
  EXPECT_NEAR(r.path_length_m, 5.0, 1e-6);
  EXPECT_EQ(r.containers_visited, 2);
  EXPECT_EQ(r.privileges, "ground_truth_container");
  JudgeParams keep;
  keep.exclude_inspection_time = false;
  EXPECT_NEAR(*Score(Trace({5.05, 0.0, 0.8}), keep)[0].time_to_container_s, 10.0, 1e-9);
}

TEST(JudgeTest, WrongPositionIsAFailure) {
  const auto rows = Score(Trace({4.0, 0.5, 0.8}), JudgeParams{});
  EXPECT_EQ(rows[0].status, "failure");
  EXPECT_EQ(rows[0].failure_reason, "wrong_object");
}

TEST(JudgeTest, ArrivalFarFromTheTableDoesNotCount) {
  EpisodeTrace t = Trace({5.0, 0.0, 0.8});
  for (auto& s : t.trajectory) s.truth.y_m = -4.0;  // the robot was never near the tables
  const auto rows = Score(t, JudgeParams{});
  EXPECT_EQ(rows[0].containers_visited, 0);
  EXPECT_FALSE(rows[0].time_to_container_s.has_value());
}

}  // namespace
}  // namespace seekbench::eval
