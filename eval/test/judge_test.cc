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

TEST(JudgeTest, NavigationFigures) {
  EpisodeTrace t = Trace({5.05, 0.0, 0.8});
  // An open 9 x 6 m floor; the agent's approach poses 1 m south of the tables.
  t.spec.footprint = scenes::Rect{-2, -3, 7, 3};
  t.spec.rooms.push_back(scenes::Room{"r", "office", t.spec.footprint});
  t.approach_poses = {Pose2{0, -1, M_PI / 2}, Pose2{5, -1, M_PI / 2}};
  t.queries[0].start_pose = Pose2{0, -1, 0};
  t.queries[0].collisions = 2;
  for (std::size_t i = 0; i < t.trajectory.size(); ++i) {
    t.trajectory[i].localization_error_m = i % 2 ? 0.03 : 0.01;
  }
  using E = planning::AgentEvent;
  t.events.insert(t.events.begin() + 4,
                  {E{5.0, "replan", 1, "", {}}, E{6.0, "recovery", 1, "", {}}});
  t.queries[0].end_event = t.events.size();
  const ResultRow r = Score(t, JudgeParams{})[0];
  ASSERT_EQ(r.status, "success");
  // The robot drove the 5 m straight line: as short as the shortest path.
  ASSERT_TRUE(r.spl.has_value());
  EXPECT_NEAR(*r.spl, 1.0, 0.02);
  EXPECT_EQ(r.collisions, 2);
  EXPECT_EQ(r.replans, 2);
  EXPECT_NEAR(*r.localization_error_m, 0.02, 1e-3);
  EXPECT_DOUBLE_EQ(*r.localization_error_max_m, 0.03);

  // A table behind an obstacle the whole floor's width: no SPL, and a not-found query whose
  // target the agent found unreachable fails as such.
  t.spec.hazards.push_back(scenes::Hazard{"wall", scenes::Hazard::Kind::kClosedDoor,
                                          Pose2{2.5, 0, M_PI / 2}, 6.0, 0.1, 2.0, -1});
  t.events.resize(5);
  t.events.push_back(E{7.0, "unreachable", 1, "no_path", {}});
  t.events.push_back(E{8.0, "gave_up", -1, "", {}});
  t.queries[0].end_event = t.events.size();
  t.queries[0].outcome = "not_found";
  const ResultRow u = Score(t, JudgeParams{})[0];
  EXPECT_FALSE(u.spl.has_value());
  EXPECT_EQ(u.failure_reason, "target_unreachable");
}

}  // namespace
}  // namespace seekbench::eval
