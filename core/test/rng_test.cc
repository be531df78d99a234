#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace seekbench {
namespace {

TEST(RngTest, ChildDependsOnlyOnSeedAndName) {
  Rng a(7);
  Rng b(7);
  a.Uniform(0, 1);  // drawing from the parent must not change its children
  EXPECT_EQ(a.Child("scene").seed(), b.Child("scene").seed());
  EXPECT_NE(a.Child("scene").seed(), a.Child("policy").seed());
  EXPECT_NE(Rng(8).Child("scene").seed(), a.Child("scene").seed());
}

TEST(RngTest, SameSeedSameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Uniform(-1, 1), b.Uniform(-1, 1));
}

TEST(RngTest, UniformIntCoversRange) {
  Rng r(1);
  int seen[4] = {0, 0, 0, 0};
  for (int i = 0; i < 400; ++i) {
    const int v = r.UniformInt(0, 3);
    ASSERT_GE(v, 0);
    ASSERT_LE(v, 3);
    ++seen[v];
  }
  for (int s : seen) EXPECT_GT(s, 50);
}

TEST(RngTest, NormalHasRoughlyRightMoments) {
  Rng r(3);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal(1.0, 2.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 1.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 2.0, 0.05);
}

// Both halves of a Box-Muller pair are used: consecutive draws must still be independent
// (uncorrelated, and so are their squares, which share the pair's radius).
TEST(RngTest, NormalPairHalvesAreIndependent) {
  Rng r(5);
  const int n = 20000;
  double sxy = 0, sx2y2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal(0.0, 1.0), y = r.Normal(0.0, 1.0);
    sxy += x * y;
    sx2y2 += x * x * y * y;
  }
  EXPECT_NEAR(sxy / n, 0.0, 0.03);
  EXPECT_NEAR(sx2y2 / n, 1.0, 0.1);  // E[x^2 y^2] = 1 for independent unit normals
  Rng a(5), b(5);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(a.Normal(0.0, 1.0), b.Normal(0.0, 1.0));
}

}  // namespace
}  // namespace seekbench
