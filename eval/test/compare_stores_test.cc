#include "eval/stats/compare_stores.h"

#include <gtest/gtest.h>

#include "eval/test/rows.h"

namespace seekbench::eval {
namespace {

ResultRow Row(const std::string& policy, long long seed, int query, bool success,
              const std::string& reason = "not_found", const std::string& asked = "mug") {
  testing::TestRow t(policy, seed, query);
  if (success) t.Success(10.0);
  ResultRow r = t;
  r.scenario = "s";
  r.query = asked;
  if (!success) r.failure_reason = reason;
  return r;
}

TEST(CompareStoresTest, PairsQueriesAndCountsWhatEachSideGainedAndLost) {
  std::vector<ResultRow> a, b;
  for (int seed = 0; seed < 10; ++seed) {
    for (int q = 0; q < 2; ++q) {
      // a succeeds on query 0 of every seed; b also on query 1 of seeds 0..5, but loses
      // query 0 of seed 9 to a slip.
      a.push_back(Row("ground_truth", seed, q, q == 0, "grasp_failed"));
      b.push_back(Row("ground_truth", seed, q, q == 0 ? seed != 9 : seed <= 5, "slipped"));
    }
  }
  // A policy only one side ran, and a query that is another one on the other side.
  a.push_back(Row("tsp", 0, 0, true));
  a.push_back(Row("ground_truth", 10, 0, true));
  b.push_back(Row("ground_truth", 10, 0, false, "not_found", "cup"));
  const std::vector<StoreComparison> c = CompareStores(a, b);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].policy, "ground_truth");
  EXPECT_EQ(c[0].success.pairs, 20);
  EXPECT_EQ(c[0].success.seeds, 10);
  EXPECT_EQ(c[0].mismatched, 1);
  EXPECT_EQ(c[0].successes_a, 10);
  EXPECT_EQ(c[0].successes_b, 15);
  EXPECT_EQ(c[0].gained, 6);
  EXPECT_EQ(c[0].lost, 1);
  EXPECT_DOUBLE_EQ(c[0].success.mean_difference, 5.0 / 20.0);
  // 7 nonzero differences, 6 of one sign: exactly 2 * 8 / 128 as extreme.
  EXPECT_DOUBLE_EQ(c[0].success.p_value, 16.0 / 128.0);
  EXPECT_EQ(c[0].failures.at("grasp_failed"), std::make_pair(10, 0));
  EXPECT_EQ(c[0].failures.at("slipped"), std::make_pair(0, 5));
  const std::string text = FormatStoreComparison(c, "main", "change");
  EXPECT_NE(text.find("6 gained, 1 lost"), std::string::npos) << text;
  const std::string json = StoreComparisonJson(c, "main", "change");
  for (const char* key : {R"("policy":"ground_truth")", R"("gained":6)", R"("lost":1)",
                          R"("pairs":20)", R"("slipped":[0,5])", R"("mismatched":1)"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
  }
}

TEST(CompareStoresTest, AStoreAgainstItselfDiffersInNothing) {
  std::vector<ResultRow> a;
  for (int seed = 0; seed < 4; ++seed) a.push_back(Row("plsa", seed, 0, seed % 2 == 0));
  const std::vector<StoreComparison> c = CompareStores(a, a);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].gained + c[0].lost, 0);
  EXPECT_DOUBLE_EQ(c[0].success.p_value, 1.0);
  EXPECT_FALSE(c[0].success.seeds_needed.has_value());
}

}  // namespace
}  // namespace seekbench::eval
