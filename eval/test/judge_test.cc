#include "eval/episode/judge.h"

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
  using T = planning::EventType;
  t.events = {E{0.0, T::kQuery, -1, "mug", {}},      E{1.0, T::kArrived, 0, "", {}},
              E{3.0, T::kInspected, 0, "", {}},      E{3.0, T::kMiss, 0, "", {}},
              E{10.0, T::kArrived, 1, "", {}},       E{11.0, T::kInspected, 1, "", {}},
              E{11.0, T::kFound, 1, "mug", reported}};
  QueryRecord q;
  q.category = "mug";
  q.target_table = 1;
  q.start_s = 0.0;
  q.end_s = 11.0;
  q.first_event = 0;
  q.end_event = t.events.size();
  q.outcome = "found";
  q.target_position_W = Eigen::Vector3d(5.0, 0.0, 0.80);
  // The mug on B, a bowl 10 cm beside it (boxes 8 x 8 x 10 cm, centres 0.80 m up).
  for (const char* name : {"mug_0", "bowl_1"}) {
    scenes::ObjectInstance o;
    o.name = name;
    o.table = 1;
    o.size_m = {0.08, 0.08, 0.10};
    t.spec.objects.push_back(o);
  }
  q.target_index = 0;
  q.objects_W = {{{5.0, 0.0, 0.80}, Eigen::Quaterniond::Identity(), {0.08, 0.08, 0.10}},
                 {{5.0, 0.10, 0.80}, Eigen::Quaterniond::Identity(), {0.08, 0.08, 0.10}}};
  q.objects_start_W = q.objects_W;
  t.queries = {q};
  t.privileges = {"ground_truth_container"};
  return t;
}

TEST(JudgeTest, ScoresArrivalTimeWithoutInspectionAndPath) {
  const auto rows = Score(Trace({5.05, 0.0, 0.8}), JudgeParams{});
  ASSERT_EQ(rows.size(), 1u);
  const ResultRow& r = rows[0];
  EXPECT_EQ(r.status, RowStatus::kSuccess);
  EXPECT_FALSE(r.first_correct);
  ASSERT_TRUE(r.time_to_container_s.has_value());
  EXPECT_NEAR(*r.time_to_container_s, 10.0 - 2.0, 1e-9);  // the 2 s at table A excluded
  // Verification: two frames, 2 s at A and 1 s at B, and B (the target's table) found.
  EXPECT_EQ(r.views_taken, 2);
  EXPECT_NEAR(r.verification_s, 3.0, 1e-9);
  EXPECT_EQ(r.decision, "found");
  EXPECT_NEAR(r.path_length_m, 5.0, 1e-6);
  EXPECT_EQ(r.containers_visited, 2);
  EXPECT_EQ(r.privileges, "ground_truth_container");
  JudgeParams keep;
  keep.exclude_inspection_time = false;
  EXPECT_NEAR(*Score(Trace({5.05, 0.0, 0.8}), keep)[0].time_to_container_s, 10.0, 1e-9);
}

TEST(JudgeTest, TheTargetTablesVerdictIsItsLastVisits) {
  EpisodeTrace t = Trace({5.05, 0.0, 0.8});
  using T = planning::EventType;
  // B judged undecided, then A found the wrong thing.
  t.events[6] = {11.0, T::kMiss, 1, "undecided: P(mug here) 40%", {}};
  t.events.push_back({12.0, T::kFound, 0, "mug", {0, 0, 0.8}});
  t.queries[0].end_event = t.events.size();
  EXPECT_EQ(Score(t, JudgeParams{})[0].decision, "undecided");
  t.events[6].detail = "absent: P(mug here) 1%";
  EXPECT_EQ(Score(t, JudgeParams{})[0].decision, "absent");
  t.events[6].detail = "no frame of the table within 15 s";
  EXPECT_EQ(Score(t, JudgeParams{})[0].decision, "");
}

TEST(JudgeTest, WrongPositionIsAFailure) {
  const auto rows = Score(Trace({4.0, 0.5, 0.8}), JudgeParams{});
  EXPECT_EQ(rows[0].status, RowStatus::kFailure);
  EXPECT_EQ(rows[0].failure_reason, "wrong_object");
}

TEST(JudgeTest, TheNearestTrueObjectMustBeTheTarget) {
  // Inside the mug's box: found, at distance 0.
  const auto hit = Score(Trace({5.01, 0.0, 0.82}), JudgeParams{});
  EXPECT_EQ(hit[0].status, RowStatus::kSuccess);
  EXPECT_EQ(hit[0].reported_object, "mug_0");
  ASSERT_TRUE(hit[0].reported_distance_m.has_value());
  EXPECT_NEAR(*hit[0].reported_distance_m, 0.0, 1e-12);
  // The bowl beside it, 10 cm from the mug's centre (a success by a 0.2 m xy radius): the
  // neighbour is the nearest object, so the wrong one.
  const auto neighbour = Score(Trace({5.0, 0.095, 0.80}), JudgeParams{});
  EXPECT_EQ(neighbour[0].status, RowStatus::kFailure);
  EXPECT_EQ(neighbour[0].failure_reason, "wrong_object");
  EXPECT_EQ(neighbour[0].reported_object, "bowl_1");
  // Nearest to the mug, but 0.16 m from its box in 3D: beside the target, not on it.
  const auto beside = Score(Trace({5.0, -0.20, 0.80}), JudgeParams{});
  EXPECT_EQ(beside[0].failure_reason, "off_target");
  EXPECT_NEAR(*beside[0].reported_distance_m, 0.16, 1e-9);
  // Height counts: 0.15 m above the mug's top.
  EXPECT_EQ(Score(Trace({5.0, -0.02, 1.00}), JudgeParams{})[0].failure_reason, "off_target");
  // A rotated box: 5 cm out along x is 1 cm outside the upright mug, inside it turned 45 deg.
  EXPECT_NEAR(*Score(Trace({5.05, 0.0, 0.80}), JudgeParams{})[0].reported_distance_m, 0.01, 1e-9);
  EpisodeTrace turned = Trace({5.05, 0.0, 0.80});
  turned.queries[0].objects_W[0].orientation_W =
      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(*Score(turned, JudgeParams{})[0].reported_distance_m, 0.0, 1e-12);
  double d = -1;
  EXPECT_EQ(NearestObject({}, Eigen::Vector3d::Zero(), &d), -1);
}

TEST(JudgeTest, TheFoundStageIsTheFirstReportOfTheTargetWhereItStoodWhenAsked) {
  EXPECT_EQ(Score(Trace({5.01, 0.0, 0.82}), JudgeParams{})[0].found_s, 11.0);
  EXPECT_FALSE(Score(Trace({5.0, 0.095, 0.80}), JudgeParams{})[0].found_s);  // the neighbour
  // A delivery: the target reported, then carried off (its box at the end is elsewhere).
  EpisodeTrace carried = Trace({5.01, 0.0, 0.82});
  carried.queries[0].objects_W[0].center_W = {0.0, -1.0, 1.0};
  carried.queries[0].stages.picked_s = 20.0;
  carried.queries[0].stages.grasp_attempts = 2;
  const ResultRow r = Score(carried, JudgeParams{})[0];
  EXPECT_EQ(r.found_s, 11.0);
  EXPECT_EQ(r.picked_s, 20.0);
  EXPECT_EQ(r.grasp_attempts, 2);
  EXPECT_FALSE(r.delivered_s);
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
  using T = planning::EventType;
  t.events.insert(t.events.begin() + 4,
                  {E{5.0, T::kReplan, 1, "", {}}, E{6.0, T::kRecovery, 1, "", {}}});
  t.queries[0].end_event = t.events.size();
  const ResultRow r = Score(t, JudgeParams{})[0];
  ASSERT_EQ(r.status, RowStatus::kSuccess);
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
  t.events.push_back(E{7.0, T::kUnreachable, 1, "no_path", {}});
  t.events.push_back(E{8.0, T::kGaveUp, -1, "", {}});
  t.queries[0].end_event = t.events.size();
  t.queries[0].outcome = "not_found";
  const ResultRow u = Score(t, JudgeParams{})[0];
  EXPECT_FALSE(u.spl.has_value());
  EXPECT_EQ(u.failure_reason, "target_unreachable");
}

}  // namespace
}  // namespace seekbench::eval
