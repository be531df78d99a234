#include "eval/episode/stages.h"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "eval/report/outcomes.h"
#include "eval/report/stage_funnel.h"
#include "eval/test/rows.h"

namespace seekbench::eval {
namespace {

// Feeds the watch at 50 Hz from t0 to t1 with one height and hold.
std::vector<PickWatch::Change> Feed(PickWatch* w, double t0, double t1, double z, bool in_hand) {
  std::vector<PickWatch::Change> changes;
  for (int k = 0; t0 + 0.02 * k < t1 - 1e-9; ++k) {
    const auto c = w->Update(t0 + 0.02 * k, z, in_hand);
    if (c != PickWatch::Change::kNone) changes.push_back(c);
  }
  return changes;
}

TEST(PickWatchTest, PickedAfterTwoSecondsLiftedInTheHand) {
  PickWatch w(/*query_start_s=*/10.0, /*rest_z_m=*/0.80);
  EXPECT_TRUE(Feed(&w, 10.0, 20.0, 0.80, true).empty());  // closed on it, not lifted
  EXPECT_TRUE(Feed(&w, 20.0, 21.0, 0.84, true).empty());  // 4 cm: not yet lifted
  EXPECT_FALSE(w.picked_s());
  const auto changes = Feed(&w, 21.0, 25.0, 0.90, true);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0], PickWatch::Change::kPicked);
  ASSERT_TRUE(w.picked_s());
  EXPECT_NEAR(*w.picked_s(), 13.0, 1e-9);  // lifted at 21 s, held to 23 s; asked at 10 s
  EXPECT_TRUE(w.holding());
  EXPECT_EQ(w.drops(), 0);
}

TEST(PickWatchTest, AShortGapIsNoDropALongOneIsAndARegraspPicksAgain) {
  PickWatch w(0.0, 0.80);
  Feed(&w, 0.0, 3.0, 0.95, true);
  ASSERT_TRUE(w.holding());
  EXPECT_TRUE(Feed(&w, 3.0, 3.3, 0.95, false).empty());  // contacts flicker for 0.3 s
  EXPECT_TRUE(Feed(&w, 3.3, 4.0, 0.95, true).empty());
  EXPECT_TRUE(Feed(&w, 4.0, 5.0, 0.70, true).empty());  // held out low, still in the hand
  EXPECT_EQ(w.drops(), 0);
  const auto drop = Feed(&w, 5.0, 6.0, 0.05, false);  // on the floor
  ASSERT_EQ(drop.size(), 1u);
  EXPECT_EQ(drop[0], PickWatch::Change::kDropped);
  EXPECT_FALSE(w.holding());
  EXPECT_EQ(w.drops(), 1);
  // Picked up again from the floor: lifted 5 cm above where it rested when asked.
  const auto again = Feed(&w, 6.0, 10.0, 0.90, true);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0], PickWatch::Change::kPicked);
  EXPECT_TRUE(w.holding());
  EXPECT_NEAR(*w.picked_s(), 2.0, 1e-9);  // the first pick's time stays
  EXPECT_EQ(w.drops(), 1);
}

TEST(PickWatchTest, OutOfTheHandWhenTheQueryEndsIsADrop) {
  PickWatch w(0.0, 0.80);
  Feed(&w, 0.0, 3.0, 0.95, true);
  Feed(&w, 3.0, 3.3, 0.10, false);  // falling; the agent ends the query before drop_s
  EXPECT_EQ(w.drops(), 0);
  EXPECT_EQ(w.EndQuery(), PickWatch::Change::kDropped);
  EXPECT_EQ(w.drops(), 1);
  EXPECT_FALSE(w.holding());
  PickWatch in_hand(0.0, 0.80);
  Feed(&in_hand, 0.0, 3.0, 0.95, true);
  EXPECT_EQ(in_hand.EndQuery(), PickWatch::Change::kNone);  // handed over in the hand
  EXPECT_TRUE(in_hand.holding());
}

TEST(PickWatchTest, OutOfTheHandOnceThePersonHasItIsNoDrop) {
  PickWatch w(0.0, 0.80);
  Feed(&w, 0.0, 3.0, 0.95, true);
  ASSERT_TRUE(w.holding());
  w.HandOver();  // over the person's palms
  EXPECT_TRUE(Feed(&w, 3.0, 6.0, 0.86, false).empty());
  EXPECT_EQ(w.EndQuery(), PickWatch::Change::kNone);
  EXPECT_EQ(w.drops(), 0);
}

TEST(PickWatchTest, LiftedOutOfTheHandIsNoPick) {
  PickWatch w(0.0, 0.80);
  EXPECT_TRUE(Feed(&w, 0.0, 5.0, 1.0, false).empty());  // knocked up, or on another table
  EXPECT_FALSE(w.picked_s());
  EXPECT_EQ(w.drops(), 0);
}

TEST(StageFunnelTest, CountsEachStageAndWhatHappenedOnTheWay) {
  std::vector<ResultRow> rows;
  for (int q = 0; q < 4; ++q) {
    ResultRow r = testing::TestRow("ground_truth", 0, q);
    if (q < 3) r.found_s = 10.0 * q + 5;
    if (q < 2) r.picked_s = 40.0, r.grasp_attempts = 1 + q;
    if (q == 0) r.carried_s = r.delivered_s = 80.0;
    r.drops = q == 1;
    r.arm_collisions = q;
    rows.push_back(r);
  }
  rows.push_back(testing::TestRow("tsp", 0, 0));
  const StageFunnel f = FunnelOf(rows, "ground_truth");
  EXPECT_EQ(f.queries, 4);
  EXPECT_EQ(f.found, 3);
  EXPECT_EQ(f.picked, 2);
  EXPECT_EQ(f.carried, 1);
  EXPECT_EQ(f.delivered, 1);
  EXPECT_EQ(f.grasp_attempts, 3);
  EXPECT_EQ(f.drops, 1);
  EXPECT_EQ(f.arm_collisions, 6);
  EXPECT_EQ(f.delivered_s, std::vector<double>{80.0});
  EXPECT_EQ(FunnelOf(rows, "tsp").found, 0);
}

TEST(OutcomesTest, SuccessAndEachFailureReasonPerPolicyInOrderOfAppearance) {
  std::vector<ResultRow> rows;
  const char* ends[] = {"", "not_found", "", "wrong_object", "not_found"};
  for (int q = 0; q < 5; ++q) {
    ResultRow r = testing::TestRow("tsp", 0, q);
    r.status = ends[q][0] ? RowStatus::kFailure : RowStatus::kSuccess;
    r.failure_reason = ends[q];
    rows.push_back(r);
  }
  ResultRow gt = testing::TestRow("ground_truth", 0, 0);
  gt.status = RowStatus::kSuccess;
  rows.push_back(gt);
  const auto o = OutcomesByPolicy(rows);
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].first, "tsp");
  EXPECT_EQ(o[0].second.queries, 5);
  EXPECT_EQ(o[0].second.successes, 2);
  EXPECT_EQ(o[0].second.failures.at("not_found"), 2);
  EXPECT_EQ(o[0].second.failures.at("wrong_object"), 1);
  EXPECT_EQ(o[1].second.successes, 1);
  EXPECT_TRUE(o[1].second.failures.empty());
  std::ostringstream md;
  WriteOutcomes(md, rows);
  EXPECT_NE(md.str().find("| policy | queries | success [95% Wilson] | not_found | wrong_object |"),
            std::string::npos)
      << md.str();
  EXPECT_NE(md.str().find("| tsp | 5 | 2 (0.400) ["), std::string::npos) << md.str();
  EXPECT_NE(md.str().find("| 2 (0.400) | 1 (0.200) |"), std::string::npos) << md.str();
  EXPECT_NE(md.str().find("| ground_truth | 1 | 1 (1.000) ["), std::string::npos) << md.str();
  std::ostringstream none;
  WriteOutcomes(none, {});
  EXPECT_NE(none.str().find("None."), std::string::npos);
}

TEST(OutcomesTest, VerificationPerVisitAndTheTargetTablesVerdicts) {
  std::vector<ResultRow> rows;
  const char* decisions[] = {"found", "found", "absent", "undecided", ""};
  for (int q = 0; q < 5; ++q) {
    ResultRow r = testing::TestRow("plsa", 0, q);
    r.containers_visited = 2;
    r.views_taken = 3;
    r.verification_s = 8.0;
    r.decision = decisions[q];
    rows.push_back(r);
  }
  const auto v = VerificationByPolicy(rows);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].second.visits, 10);
  EXPECT_EQ(v[0].second.views, 15);
  EXPECT_EQ(v[0].second.decisions.at("found"), 2);
  EXPECT_EQ(v[0].second.decisions.at(""), 1);
  std::ostringstream md;
  WriteVerification(md, rows);
  EXPECT_NE(md.str().find("| plsa | 10 | 1.500 | 4.000 | 2 (0.400) | 1 (0.200) | 1 (0.200) | 1 "
                          "(0.200) |"),
            std::string::npos)
      << md.str();
  std::ostringstream none;
  WriteVerification(none, {});
  EXPECT_NE(none.str().find("None."), std::string::npos);
}

}  // namespace
}  // namespace seekbench::eval
