#include "planning/search_policy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace seekbench::planning {
namespace {

// Tables on a line at x = 0, 1, ..., with Euclidean path lengths between them.
SearchContext LineContext(std::vector<double> xs, double robot_x) {
  SearchContext ctx;
  auto pts = std::make_shared<std::vector<double>>(xs);
  ctx.robot = Pose2{robot_x, 0, 0};
  for (int i = 0; i < static_cast<int>(xs.size()); ++i) ctx.unvisited.push_back(i);
  ctx.path_from_robot = [pts, robot_x](int i) { return std::abs((*pts)[i] - robot_x); };
  ctx.path_between = [pts](int i, int j) { return std::abs((*pts)[i] - (*pts)[j]); };
  return ctx;
}

class FixedOracle : public Privileged {
 public:
  std::optional<int> TargetTable(const std::string&) const override { return 2; }
};

// The contract every policy must honour.
TEST(SearchPolicyContractTest, EveryPolicyReturnsAnUnvisitedTable) {
  FixedOracle oracle;
  for (const auto& name : SearchPolicyNames()) {
    auto policy = MakeSearchPolicy(name, &oracle);
    EXPECT_EQ(policy->name(), name);
    Rng rng(3);
    SearchContext ctx = LineContext({0, 1, 2, 3, 4}, 0.5);
    while (!ctx.unvisited.empty()) {
      const int next = policy->Next(ctx, &rng);
      auto it = std::find(ctx.unvisited.begin(), ctx.unvisited.end(), next);
      ASSERT_NE(it, ctx.unvisited.end()) << name;
      ctx.unvisited.erase(it);
    }
  }
}

TEST(SearchPolicyTest, FactoryErrors) {
  EXPECT_THROW(MakeSearchPolicy("psychic", nullptr), std::invalid_argument);
  EXPECT_THROW(MakeSearchPolicy("ground_truth", nullptr), std::invalid_argument);
  FixedOracle oracle;
  EXPECT_EQ(MakeSearchPolicy("ground_truth", &oracle)->privileges().size(), 1u);
  EXPECT_TRUE(MakeSearchPolicy("tsp", nullptr)->privileges().empty());
}

TEST(SearchPolicyTest, GroundTruthGoesStraightToTheTarget) {
  FixedOracle oracle;
  auto p = MakeSearchPolicy("ground_truth", &oracle);
  Rng rng(0);
  EXPECT_EQ(p->Next(LineContext({0, 1, 2, 3}, 0.0), &rng), 2);
}

TEST(ShortestTourTest, MatchesBruteForce) {
  Rng rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 6;
    std::vector<Eigen::Vector2d> pts(n);
    for (auto& p : pts) p = Eigen::Vector2d(rng.Uniform(0, 10), rng.Uniform(0, 10));
    SearchContext ctx;
    for (int i = 0; i < n; ++i) ctx.unvisited.push_back(i);
    ctx.path_from_robot = [&](int i) { return pts[i].norm(); };
    ctx.path_between = [&](int i, int j) { return (pts[i] - pts[j]).norm(); };
    auto tour_length = [&](const std::vector<int>& order) {
      double len = ctx.path_from_robot(order[0]);
      for (int i = 1; i < n; ++i) len += ctx.path_between(order[i - 1], order[i]);
      return len;
    };
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    double best = 1e18;
    do best = std::min(best, tour_length(perm));
    while (std::next_permutation(perm.begin(), perm.end()));
    const auto tour = ShortestTour(ctx);
    ASSERT_EQ(static_cast<int>(tour.size()), n);
    EXPECT_NEAR(tour_length(tour), best, 1e-9);
  }
}

TEST(SearchPolicyTest, RandomIsSeeded) {
  auto a = MakeSearchPolicy("random", nullptr), b = MakeSearchPolicy("random", nullptr);
  Rng ra(5), rb(5);
  const SearchContext ctx = LineContext({0, 1, 2, 3, 4, 5, 6}, 0.0);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(a->Next(ctx, &ra), b->Next(ctx, &rb));
}

}  // namespace
}  // namespace seekbench::planning
