#include "eval/episode/episode.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "eval/episode/judge.h"
#include "eval/episode/load.h"
#include "eval/episode/models.h"
#include "eval/test/test_paths.h"
#include "scenes/scene_spec.h"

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

TEST(EpisodeTest, AQueryGlimpsedWhileDrivingIsADivertThatEndsFound) {
  // Seed 4 (random): driving to table D the robot passes table B with the tablet it was asked
  // for (as the tests' recognizer sees it; the episode is deterministic).
  const auto models = LoadRecognizer(testing::kModels);
  const EpisodeTrace t = RunEpisode(Small(), 4, "random", models);
  int divert_table = -1;
  bool found_there = false;
  for (const auto& e : t.events) {
    if (e.type == planning::EventType::kDivert && divert_table < 0) divert_table = e.table;
    if (divert_table >= 0 && e.type == planning::EventType::kFound) {
      found_there = e.table == divert_table;
      break;
    }
  }
  ASSERT_GE(divert_table, 0) << "no divert";
  EXPECT_TRUE(found_there);
  // Without glimpses the robot drives on.
  scenarios::Scenario off = Small();
  off.agent.glimpses = false;
  for (const auto& e : RunEpisode(off, 4, "random", models).events) {
    EXPECT_NE(e.type, planning::EventType::kGlimpse);
    EXPECT_NE(e.type, planning::EventType::kDivert);
  }
}

TEST(EpisodeTest, DeliveringGraspsWhatWasFoundOrEndsWithARecordedReason) {
  const auto models = LoadRecognizer(testing::kModels);
  scenarios::Scenario s = Small();
  s.queries.task = scenarios::Task::kDeliver;
  const std::set<std::string> outcomes = {"delivered",         "no_grasp",
                                          "ungraspable",       "grasp_failed",
                                          "slipped",           "person_unreachable",
                                          "nothing_delivered", "wrong_object_delivered",
                                          "not_found",         "timeout"};
  int found = 0, looked = 0;
  for (long long seed : {0, 1}) {
    const EpisodeTrace t = RunEpisode(s, seed, "ground_truth", models);
    for (const auto& q : t.queries) {
      EXPECT_TRUE(outcomes.count(q.outcome)) << q.outcome;
      bool was_found = false, grasped = false, went = false;
      for (std::size_t e = q.first_event; e < q.end_event; ++e) {
        const auto& ev = t.events[e];
        was_found = was_found || ev.type == planning::EventType::kFound;
        looked += ev.type == planning::EventType::kGraspLook;
        grasped = grasped || ev.type == planning::EventType::kGrasped;
        went = went || (grasped && ev.type == planning::EventType::kGoToPerson);
        // Nothing is grasped before it was found.
        if (ev.type == planning::EventType::kGraspPlan) {
          EXPECT_TRUE(was_found);
        }
      }
      found += was_found;
      if (grasped) {
        EXPECT_TRUE(went);
      }
      if (q.outcome == "delivered") {
        EXPECT_TRUE(grasped);
      }
      if (was_found) {
        EXPECT_NE(q.outcome, "not_found");
      }
    }
  }
  EXPECT_GT(found, 0);
  EXPECT_GT(looked, 0);
}

TEST(EpisodeTest, TheMagicGraspAttachesInPlaceOfTheFingersHoldAndIsRecorded) {
  const auto models = LoadRecognizer(testing::kModels);
  scenarios::Scenario s = Small();
  s.queries.task = scenarios::Task::kDeliver;
  s.privileges = {planning::Privilege::kGrasp};
  int attached = 0, delivered = 0;
  for (long long seed : {0, 1}) {
    const EpisodeTrace t = RunEpisode(s, seed, "ground_truth", models);
    for (const auto& r : Score(t, {})) EXPECT_EQ(r.privileges, "ground_truth_container,grasp");
    for (const auto& q : t.queries) {
      bool held = false;
      for (std::size_t e = q.first_event; e < q.end_event; ++e) {
        const auto& ev = t.events[e];
        if (ev.type == planning::EventType::kMagicGrasp) {
          held = ev.detail == "attached (privileged)";
          attached += held;
        }
        // Held means attached: no grasp succeeds on the fingers alone.
        if (ev.type == planning::EventType::kGrasped) {
          EXPECT_TRUE(held);
        }
      }
      delivered += q.outcome == "delivered";
      // Every delivery goes to one of the home's people; delivered means it rests in their
      // palms, carried there in the hand.
      EXPECT_GE(q.person, 0);
      EXPECT_LT(q.person, static_cast<int>(t.spec.people.size()));
      if (q.outcome == "delivered") {
        EXPECT_TRUE(held);
        EXPECT_TRUE(q.stages.carried_s);
        EXPECT_TRUE(q.stages.delivered_s);
      }
    }
  }
  EXPECT_GT(attached, 0);
  EXPECT_GT(delivered, 0);
}

TEST(EpisodeTest, WithoutTablesOnTheMapTheRobotExploresFindsThemAndSearchesThem) {
  // prior_map: rooms: walls, doors and rooms only. The frontier policy explores the nearest
  // frontier, adds the tables its camera finds, inspects them; the same seed does the same.
  const auto models = LoadRecognizer(testing::kModels);
  scenarios::Scenario s = Small();
  s.prior_map = scenarios::PriorMapKind::kRooms;
  s.queries.count = 1;
  const EpisodeTrace t = RunEpisode(s, 0, "frontier", models);
  int explores = 0, found_tables = 0, arrivals = 0;
  for (const auto& e : t.events) {
    explores += e.type == planning::EventType::kExplore;
    if (e.type == planning::EventType::kTableFound && e.table >= 0)
      ++found_tables;  // a scene table
    if (e.type == planning::EventType::kArrived) {
      ++arrivals;
      EXPECT_GE(e.table, 0) << e.detail;  // only tables are inspected, mapped to the scene's
    }
  }
  EXPECT_GE(explores, 2);
  EXPECT_GE(found_tables, 1);
  EXPECT_GE(arrivals, 1);
  ASSERT_EQ(t.queries.size(), 1u);
  const std::string& outcome = t.queries[0].outcome;
  EXPECT_TRUE(outcome == "found" || outcome == "not_found") << outcome;
  if (outcome == "not_found") {
    EXPECT_NE(t.events.back().detail.find("no frontier left"), std::string::npos);
  }
  for (const auto& r : Score(t, {})) EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(RunEpisode(s, 0, "frontier", models).trajectory_hash, t.trajectory_hash);
}

TEST(EpisodeTest, SameSeedSameRowsAndTrajectory) {
  const auto models = LoadRecognizer(testing::kModels);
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
  const auto models = LoadRecognizer(testing::kModels);
  // Glimpses off: what the policy chooses is the first table visited. (A glimpse of the tests'
  // tiny recognizer from afar can divert the robot; diverting is the executive's, tested in
  // AQueryGlimpsedWhileDrivingIsADivertThatEndsFound.)
  scenarios::Scenario s = Small();
  s.agent.glimpses = false;
  // The tests' tiny recognizer (2 x 3 views a category at 320 x 240) misses some objects,
  // so only queries it recognizes must end at the first table; two homes, four queries.
  std::vector<ResultRow> rows;
  for (long long seed : {1, 3}) {
    const auto some = Score(RunEpisode(s, seed, "ground_truth", models), {});
    ASSERT_EQ(some.size(), 2u);
    rows.insert(rows.end(), some.begin(), some.end());
  }
  int successes = 0;
  for (const auto& r : rows) {
    EXPECT_TRUE(r.first_correct) << r.seed << " q" << r.query_index << " " << r.failure_reason;
    EXPECT_EQ(r.privileges, "ground_truth_container");
    if (r.status != RowStatus::kSuccess) continue;
    ++successes;
    EXPECT_EQ(r.containers_visited, 1);
  }
  EXPECT_GE(successes, 1) << rows[0].failure_reason << " " << rows[1].failure_reason << " "
                          << rows[2].failure_reason << " " << rows[3].failure_reason;
}

TEST(EpisodeTest, ModulesSwappedForGroundTruthAreRecordedAndDoTheirPart) {
  const auto models = LoadRecognizer(testing::kModels);
  scenarios::Scenario s = Small();
  s.privileges = {planning::Privilege::kPerception, planning::Privilege::kLocalization,
                  planning::Privilege::kTargetTable};
  const EpisodeTrace t = RunEpisode(s, 1, "tsp", models);
  const auto rows = Score(t, {});
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& r : rows) {
    EXPECT_EQ(r.privileges, "target_table,perception,localization");
    // The target's table first, the object recognized for certain, the pose exact.
    EXPECT_EQ(r.status, RowStatus::kSuccess) << r.failure_reason;
    EXPECT_TRUE(r.first_correct);
    EXPECT_EQ(r.containers_visited, 1);
    ASSERT_TRUE(r.localization_error_m.has_value());
    EXPECT_LT(*r.localization_error_m, 1e-6);
  }
  int inspected = 0;
  for (const auto& e : t.events) {
    if (e.type != planning::EventType::kInspected) continue;
    ++inspected;
    EXPECT_NE(e.detail.find("(100%)"), std::string::npos) << e.detail;
  }
  EXPECT_GE(inspected, 2);
}

TEST(EpisodeTest, HonestPoliciesCarryNoPrivilegesAndSearchUntilFound) {
  const auto models = LoadRecognizer(testing::kModels);
  const EpisodeTrace trace = RunEpisode(Small(), 2, "tsp", models);
  // The agent's world model holds what it recognized, on which table.
  EXPECT_NE(trace.world_model.ToJson().find("{\"kind\":\"on\",\"from\":"), std::string::npos)
      << trace.world_model.ToJson();
  EXPECT_NE(trace.world_model.ToJson().find("\"name\":\"sought\""), std::string::npos);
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
  const auto models = LoadRecognizer(testing::kModels);
  const EpisodeTrace t = RunEpisode(LoadScenarioFile(path, {}), 2, "tsp", models);
  double odometry = 0, estimate = 0;
  for (const auto& s : t.trajectory) {
    odometry = std::max(odometry, (s.truth.position() - s.odometry.position()).norm());
    estimate = std::max(estimate, (s.truth.position() - s.estimate.position()).norm());
  }
  EXPECT_GT(odometry, 0.15);
  EXPECT_LT(estimate, 0.05);
}

scenarios::Scenario TwoRooms(const std::string& name, const std::string& scene) {
  const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(path) << "name: " << name << "\nscene: {generator: thesis_two_rooms, " << scene
                      << "}\nrobot: {camera: {width: 320, height: 240}}\n"
                         "queries: {count: 5, start: home, timeout_s: 200}\nsim: {settle_s: 0.5}\n";
  return LoadScenarioFile(path, {});
}

// The room of the robot's start, and whether each query's table is in it.
std::vector<bool> SameRoom(const EpisodeTrace& t) {
  const int home = scenes::RoomAt(t.spec, t.spec.robot_start.position());
  std::vector<bool> out;
  for (const auto& q : t.queries) out.push_back(t.spec.tables[q.target_table].room == home);
  return out;
}

TEST(EpisodeTest, ADoorwayBarelyWiderThanTheRobotIsDrivenThrough) {
  // 0.76 m: the 0.56 m base with 10 cm to spare on each side.
  const auto models = LoadRecognizer(testing::kModels);
  const EpisodeTrace t =
      RunEpisode(TwoRooms("narrow", "door_width_m: 0.76"), 0, "ground_truth", models);
  const auto rows = Score(t, {});
  const auto same = SameRoom(t);
  ASSERT_EQ(rows.size(), 5u);
  int through = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    // The robot reaches the right table (recognizing what is on it is perception's part).
    EXPECT_TRUE(rows[i].time_to_container_s.has_value()) << i << ": " << rows[i].failure_reason;
    EXPECT_EQ(rows[i].collisions, 0) << i;
    through += !same[i];
  }
  EXPECT_GE(through, 1);  // at least one query led through the door
}

TEST(EpisodeTest, AClosedDoorWithNoOtherRouteEndsTheQueryWithAReason) {
  const auto models = LoadRecognizer(testing::kModels);
  const scenarios::Scenario s = TwoRooms("closed", "hazards: {closed_doors: 1}");
  const EpisodeTrace t = RunEpisode(s, 0, "ground_truth", models);
  ASSERT_EQ(t.spec.hazards.size(), 1u);
  const auto rows = Score(t, {});
  const auto same = SameRoom(t);
  ASSERT_EQ(rows.size(), 5u);
  int cut_off = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (same[i]) {
      EXPECT_TRUE(rows[i].time_to_container_s.has_value()) << i << ": " << rows[i].failure_reason;
      continue;
    }
    ++cut_off;
    EXPECT_EQ(rows[i].failure_reason, "target_unreachable") << i;
    EXPECT_FALSE(rows[i].spl.has_value());
    EXPECT_LT(rows[i].sim_time_s, s.queries.timeout_s);  // it gave up; it did not time out
    bool door_seen = false;
    for (std::size_t e = t.queries[i].first_event; e < t.queries[i].end_event; ++e) {
      door_seen = door_seen || t.events[e].type == planning::EventType::kDoorBlocked;
    }
    EXPECT_TRUE(door_seen || i > 0) << i;  // seen once, remembered in the world model
  }
  EXPECT_GE(cut_off, 1);
}

}  // namespace
}  // namespace seekbench::eval
namespace seekbench::eval {
namespace {

TEST(EpisodeTest, BoxesOnTheFloorAndAPersonInADoorwayAreDrivenAroundWithoutTouchingThem) {
  // Procedural home seed 2 with three boxes and a person in a doorway: without the guard on
  // the map and on what the laser saw (kept after it has passed it: the laser sees nothing
  // behind the base) the robot touched walls and a box 5 times in this episode.
  const auto models = LoadRecognizer(testing::kModels);
  const EpisodeTrace t = RunEpisode(
      LoadScenarioFile(std::string(testing::kSourceDir) + "/scenarios/procedural/homes.yaml",
                       {"scene.hazards.floor_boxes=3", "scene.hazards.people_in_doorways=1"}),
      2, "tsp", models);
  int collisions = 0;
  std::string what;
  for (const auto& q : t.queries) {
    collisions += q.collisions;
    for (const auto& [s, c] : q.collision_log) what += " " + c;
  }
  EXPECT_EQ(collisions, 0) << what;
}

}  // namespace
}  // namespace seekbench::eval

namespace seekbench::eval {
namespace {

AgentModels ModelsWithWords() {
  return AgentModels(LoadRecognizer(testing::kModels),
                     std::make_shared<const perception::WordVectors>(
                         perception::WordVectors::Open(SEEKBENCH_TEST_WORD_VECTORS)));
}

scenarios::Scenario Plsa(const std::string& name, const std::string& extra) {
  const std::string path = ::testing::TempDir() + "/plsa_" + name + ".yaml";
  std::ofstream(path) << "name: " << name
                      << "\nscene: {generator: thesis_two_rooms, objects_per_table: 2}\n"
                         "robot: {camera: {width: 320, height: 240}}\n"
                         "passive_learning: {wander_s: 90, buffer_images: 30}\n"
                         "queries: {count: 10, distinct_objects: true, wording: mixed, task: "
                         "rank, start: continue}\nsim: {settle_s: 0.5}\n"
                      << extra;
  return LoadScenarioFile(path, {});
}

TEST(PlsaEpisodeTest, ThePassivePhaseTeachesTheTablesAndThePlsaRanksByWhatItLearned) {
  const AgentModels models = ModelsWithWords();
  const scenarios::Scenario s = Plsa("rank", "");
  const EpisodeTrace t = RunEpisode(s, 0, "plsa", models);
  ASSERT_TRUE(t.failure_reason.empty()) << t.failure_reason;
  EXPECT_NEAR(t.passive_end_s - t.passive_start_s, 90.0, 0.5);
  EXPECT_EQ(t.passive_collisions, 0);
  std::set<int> tables;
  for (const auto& [table, image] : t.learned_images) tables.insert(table);
  EXPECT_GE(tables.size(), 4u) << "pictures of only " << tables.size() << " tables";
  // No "arrived" while learning: the judge scores queries only.
  for (std::size_t e = 0; e < t.queries.front().first_event; ++e)
    EXPECT_NE(t.events[e].type, planning::EventType::kArrived);
  JudgeParams jp;
  const auto rows = Score(t, jp);
  ASSERT_EQ(rows.size(), 10u);
  int right = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const QueryRecord& q = t.queries[i];
    EXPECT_FALSE(q.request.empty());
    EXPECT_EQ(q.semantic_scores.size(), t.spec.tables.size());
    EXPECT_EQ(rows[i].failure_reason.empty(), rows[i].status == RowStatus::kSuccess);
    EXPECT_EQ(rows[i].path_length_m, 0.0);  // rank only: the robot does not move
    right += rows[i].first_correct;
    // The first choice is the table with the highest similarity.
    int best = -1;
    for (int k = 0; k < static_cast<int>(q.semantic_scores.size()); ++k) {
      if (q.semantic_scores[k] && (best < 0 || *q.semantic_scores[k] > *q.semantic_scores[best]))
        best = k;
    }
    EXPECT_EQ(rows[i].first_correct, best == q.target_table) << q.request;
  }
  EXPECT_GE(right, 5) << "the PLSA should beat a random table (1 in 5) by far";
  // Deterministic: the same episode again gives the same rows and trajectory.
  const EpisodeTrace again = RunEpisode(s, 0, "plsa", models);
  EXPECT_EQ(again.trajectory_hash, t.trajectory_hash);
  EXPECT_EQ(again.learned_images.size(), t.learned_images.size());
  const auto rows_again = Score(again, jp);
  for (std::size_t i = 0; i < rows.size(); ++i)
    EXPECT_EQ(rows_again[i].semantic_scores, rows[i].semantic_scores);
  // The passive phase does not depend on the policy: direct matching learned the same.
  const EpisodeTrace direct = RunEpisode(s, 0, "plsa_direct", models);
  EXPECT_EQ(direct.learned_images.size(), t.learned_images.size());
}

TEST(PlsaEpisodeTest, WithoutAPassivePhaseThePlsaFallsBackAndSaysWhy) {
  const AgentModels models = ModelsWithWords();
  const scenarios::Scenario s = Plsa("nothing_seen", "");
  scenarios::Scenario none = s;
  none.passive_learning.wander_s = 0;
  none.queries.count = 2;
  const EpisodeTrace t = RunEpisode(none, 0, "plsa", models);
  for (const auto& q : t.queries) {
    EXPECT_EQ(q.fallback, "tsp (no table left with labels in the semantic memory)");
    EXPECT_EQ(q.outcome, "ranked");
  }
  // Without word vectors the semantic policies are refused up front.
  EXPECT_THROW(RunEpisode(s, 0, "plsa", LoadRecognizer(testing::kModels)), std::invalid_argument);
}

}  // namespace
}  // namespace seekbench::eval
