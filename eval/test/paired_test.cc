#include "eval/stats/paired.h"

#include <gtest/gtest.h>

#include <cmath>

#include "eval/test/rows.h"

namespace seekbench::eval {
namespace {

ResultRow Row(const std::string& policy, long long seed, int query, std::optional<double> time,
              bool first) {
  testing::TestRow row(policy, seed, query);
  if (time) row.Success(time);
  return row.FirstCorrect(first);
}

TEST(PairedTest, SignFlipIsExactForSmallSamples) {
  // All 4 differences positive: only "all +" and "all -" are as extreme: 2 / 16.
  EXPECT_DOUBLE_EQ(SignFlipPValue({1, 2, 3, 4}), 2.0 / 16.0);
  EXPECT_DOUBLE_EQ(SignFlipPValue({0, 0}), 1.0);
  // Zeros do not count as flips: {5, 0} is as extreme as its flip only.
  EXPECT_DOUBLE_EQ(SignFlipPValue({5, 0}), 1.0);
  // A balanced sample is not significant.
  EXPECT_GT(SignFlipPValue({1, -1, 2, -2, 3, -3}), 0.9);
  // Beyond the exact limit, the seeded Monte Carlo agrees with the normal approximation.
  std::vector<double> d;
  for (int i = 0; i < 40; ++i) d.push_back(i % 3 == 0 ? -1.0 : 1.0);
  const double p = SignFlipPValue(d);
  EXPECT_EQ(p, SignFlipPValue(d));  // seeded
  EXPECT_GT(p, 0.02);
  EXPECT_LT(p, 0.12);
}

TEST(PairedTest, PairsOnlyCommonQueriesAndSaysWhatItNeeds) {
  std::vector<ResultRow> rows;
  for (int seed = 0; seed < 5; ++seed) {
    for (int q = 0; q < 2; ++q) {
      rows.push_back(Row("slow", seed, q, 20.0 + seed + q, false));
      rows.push_back(Row("fast", seed, q,
                         seed == 4 && q == 1 ? std::nullopt : std::optional<double>(12.0 + seed),
                         true));
    }
  }
  rows.push_back(Row("slow", 9, 0, 99.0, false));  // no partner: not paired
  const auto c = ComparePaired(rows, "slow", "fast", PairedMetric::kTimeToContainer);
  EXPECT_EQ(c.pairs, 9);  // 10 common queries, one without a time for "fast"
  EXPECT_EQ(c.seeds, 5);
  EXPECT_NEAR(c.mean_difference, (8.0 * 5 + 9.0 * 4) / 9.0, 1e-9);
  EXPECT_LE(c.ci95.lo, c.mean_difference);
  EXPECT_GE(c.ci95.hi, c.mean_difference);
  EXPECT_DOUBLE_EQ(c.p_value, 2.0 / 512.0);  // all 9 positive
  ASSERT_TRUE(c.seeds_needed.has_value());
  const double n_pairs = std::pow(2.8015852 * c.sd_difference / c.mean_difference, 2);
  EXPECT_EQ(*c.seeds_needed, std::max(1LL, (long long)std::ceil(n_pairs / (9.0 / 5.0))));
  const auto first = ComparePaired(rows, "slow", "fast", PairedMetric::kFirstCorrect);
  EXPECT_EQ(first.pairs, 10);
  EXPECT_DOUBLE_EQ(first.mean_difference, -1.0);
  // Against ground_truth the difference is the regret (policy minus the bound).
  for (auto& r : rows) {
    if (r.policy == "fast") r.policy = "ground_truth";
  }
  const auto all = CompareAll(rows, {"ground_truth", "slow"});
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.front().a, "slow");
  EXPECT_EQ(all.front().b, "ground_truth");
  EXPECT_THROW(ComparePaired(rows, "slow", "slow", PairedMetric::kSuccess), std::invalid_argument);
}

TEST(PairedTest, MedianAndItsBootstrapInterval) {
  EXPECT_DOUBLE_EQ(Median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_THROW(Median({}), std::invalid_argument);
  const std::vector<double> v = {1, 2, 3, 4, 5, 6, 7, 8, 9, 100};
  const Interval ci = BootstrapMedianInterval(v);
  EXPECT_LE(ci.lo, 5.5);
  EXPECT_GE(ci.hi, 5.5);
  EXPECT_LT(ci.hi, 100.0);  // the median resists the outlier; the mean's interval does not
  EXPECT_GT(BootstrapMeanInterval(v).hi, ci.hi);
  EXPECT_EQ(BootstrapMedianInterval(v).lo, ci.lo);  // seeded
}

}  // namespace
}  // namespace seekbench::eval
