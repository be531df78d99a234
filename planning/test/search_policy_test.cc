#include "planning/search_policy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "planning/test/fakes.h"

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

using testing::AbortingOracle;

// The oracle as the episode runner grants it: only to a policy that declares a privilege.
const Privileged* Granted(const std::string& name, const Privileged* oracle) {
  return DeclaredPrivileges(name).empty() ? nullptr : oracle;
}

// The contract every policy must honour.
TEST(SearchPolicyContractTest, EveryPolicyReturnsAnUnvisitedTable) {
  const testing::FixedOracle oracle(2);
  for (const auto& name : SearchPolicyNames()) {
    auto policy = MakeSearchPolicy(name, Granted(name, &oracle));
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

TEST(SearchPolicyContractTest, OnlyAPolicyThatDeclaresAPrivilegeReachesTheOracle) {
  const AbortingOracle oracle;
  for (const auto& name : SearchPolicyNames()) {
    const auto declared = DeclaredPrivileges(name);
    if (declared.empty()) {
      EXPECT_THROW(MakeSearchPolicy(name, &oracle), std::invalid_argument) << name;
      // Granted nothing, an honest policy runs a whole search without the oracle.
      auto policy = MakeSearchPolicy(name, Granted(name, &oracle));
      EXPECT_TRUE(policy->privileges().empty()) << name;
      Rng rng(5);
      SearchContext ctx = LineContext({0, 1, 2, 3}, 1.5);
      while (!ctx.unvisited.empty()) {
        const int next = policy->Next(ctx, &rng);
        ctx.unvisited.erase(std::find(ctx.unvisited.begin(), ctx.unvisited.end(), next));
      }
    } else {
      auto policy = MakeSearchPolicy(name, Granted(name, &oracle));
      EXPECT_EQ(policy->privileges(), declared) << name;
      Rng rng(5);
      EXPECT_DEATH(policy->Next(LineContext({0, 1, 2, 3}, 1.5), &rng), "") << name;
    }
  }
  EXPECT_THROW(DeclaredPrivileges("psychic"), std::invalid_argument);
}

TEST(SearchPolicyTest, FactoryErrors) {
  EXPECT_THROW(MakeSearchPolicy("psychic", nullptr), std::invalid_argument);
  EXPECT_THROW(MakeSearchPolicy("ground_truth", nullptr), std::invalid_argument);
  const testing::FixedOracle oracle(2);
  EXPECT_EQ(MakeSearchPolicy("ground_truth", &oracle)->privileges().size(), 1u);
  EXPECT_TRUE(MakeSearchPolicy("tsp", nullptr)->privileges().empty());
}

TEST(SearchPolicyTest, GroundTruthGoesStraightToTheTarget) {
  const testing::FixedOracle oracle(2);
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

namespace seekbench::planning {
namespace {

// A context whose tables have these semantic similarities (nullopt: never seen).
SearchContext Semantic(std::vector<double> xs, double robot_x,
                       std::vector<std::optional<double>> ss) {
  SearchContext ctx = LineContext(std::move(xs), robot_x);
  auto scores = std::make_shared<std::vector<std::optional<double>>>(std::move(ss));
  ctx.similarity = [scores](int i) { return (*scores)[i]; };
  ctx.direct_match = [scores](int i) -> std::optional<int> {
    if (!(*scores)[i]) return std::nullopt;
    return *(*scores)[i] > 0.5 ? 1 : 0;
  };
  return ctx;
}

TEST(InformedPolicyTest, PlsaGoesByDescendingSimilarityThenFallsBackForUnseenTables) {
  auto plsa = MakeSearchPolicy("plsa", nullptr);
  SearchContext ctx = Semantic({0, 1, 2, 3}, 0.0, {0.2, std::nullopt, 0.7, 0.4});
  std::string note;
  ctx.note = &note;
  Rng rng(1);
  std::vector<int> order;
  while (!ctx.unvisited.empty()) {
    note.clear();
    const int next = plsa->Next(ctx, &rng);
    order.push_back(next);
    if (next == 1) {
      EXPECT_EQ(note, "tsp (no table left with labels in the semantic memory)");
    } else {
      EXPECT_TRUE(note.empty()) << note;
    }
    ctx.unvisited.erase(std::find(ctx.unvisited.begin(), ctx.unvisited.end(), next));
  }
  EXPECT_EQ(order, (std::vector<int>{2, 3, 0, 1}));
}

TEST(InformedPolicyTest, WithoutSimilaritiesTheFallbackChooseAndTheReasonIsRecorded) {
  PolicyOptions o;
  o.fallback = "tsp";
  for (const char* name : {"plsa", "expected_time"}) {
    auto policy = MakeSearchPolicy(name, nullptr, o);
    SearchContext ctx = Semantic({3, 1, 2}, 0.0, {0.9, 0.1, 0.1});
    ctx.no_similarity = "no known word in 'zxqv'";
    std::string note;
    ctx.note = &note;
    Rng rng(1);
    EXPECT_EQ(policy->Next(ctx, &rng), 1) << name;  // the tour's first: the nearest end
    EXPECT_EQ(note, "tsp (no known word in 'zxqv')") << name;
  }
  auto direct = MakeSearchPolicy("plsa_direct", nullptr, o);
  SearchContext ctx = Semantic({3, 1, 2}, 0.0, {0.9, 0.1, 0.1});
  ctx.empty_request = true;
  std::string note;
  ctx.note = &note;
  Rng rng(1);
  EXPECT_EQ(direct->Next(ctx, &rng), 1);
  EXPECT_EQ(note, "tsp (empty request)");
  // An informed fallback is refused.
  o.fallback = "plsa";
  EXPECT_THROW(MakeSearchPolicy("plsa", nullptr, o), std::invalid_argument);
}

TEST(InformedPolicyTest, DirectMatchBreaksTiesAtRandomAmongTheBest) {
  auto direct = MakeSearchPolicy("plsa_direct", nullptr);
  std::set<int> chosen;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    SearchContext ctx = Semantic({0, 1, 2, 3}, 0.0, {0.9, 0.1, 0.8, std::nullopt});
    Rng rng(seed);
    chosen.insert(direct->Next(ctx, &rng));
  }
  EXPECT_EQ(chosen, (std::set<int>{0, 2}));  // both match once; 1 does not, 3 was never seen
}

// Expected arrival time at the right table of an order, by brute force.
double ExpectedTime(const SearchContext& ctx, const std::vector<int>& order,
                    const std::vector<double>& p, const PolicyOptions& o) {
  double t = 0, e = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    t += (k == 0 ? ctx.path_from_robot(order[0]) : ctx.path_between(order[k - 1], order[k])) /
         o.travel_speed_mps;
    if (k > 0) t += o.inspection_s;
    const auto at = std::find(ctx.unvisited.begin(), ctx.unvisited.end(), order[k]);
    e += p[at - ctx.unvisited.begin()] * t;
  }
  return e;
}

TEST(ExpectedTimeOrderTest, IsOptimalByBruteForceAndGoodBeyondTwelveTables) {
  Rng rng(7);
  PolicyOptions o;
  o.travel_speed_mps = 0.5;
  o.inspection_s = 3.0;
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 2 + trial % 6;
    std::vector<double> xs, p;
    for (int i = 0; i < n; ++i)
      xs.push_back(rng.Uniform(-5.0, 5.0)), p.push_back(rng.Uniform(0.01, 1.0));
    const double sum = std::accumulate(p.begin(), p.end(), 0.0);
    for (double& x : p) x /= sum;
    const SearchContext ctx = LineContext(xs, 0.0);
    const std::vector<int> order = ExpectedTimeOrder(ctx, p, o);
    std::vector<int> perm = ctx.unvisited;
    double best = 1e18;
    do {
      best = std::min(best, ExpectedTime(ctx, perm, p, o));
    } while (std::next_permutation(perm.begin(), perm.end()));
    EXPECT_NEAR(ExpectedTime(ctx, order, p, o), best, 1e-9) << "trial " << trial;
  }
  // 14 tables: the heuristic is a permutation and no worse than visiting by probability.
  std::vector<double> xs, p;
  for (int i = 0; i < 14; ++i)
    xs.push_back(rng.Uniform(-8.0, 8.0)), p.push_back(rng.Uniform(0.01, 1.0));
  const double sum = std::accumulate(p.begin(), p.end(), 0.0);
  for (double& x : p) x /= sum;
  const SearchContext ctx = LineContext(xs, 0.0);
  std::vector<int> order = ExpectedTimeOrder(ctx, p, o);
  std::vector<int> by_p = ctx.unvisited;
  std::sort(by_p.begin(), by_p.end(), [&](int a, int b) { return p[a] > p[b]; });
  EXPECT_LE(ExpectedTime(ctx, order, p, o), ExpectedTime(ctx, by_p, p, o) + 1e-9);
  std::sort(order.begin(), order.end());
  EXPECT_EQ(order, ctx.unvisited);
}

TEST(InformedPolicyTest, ExpectedTimeTradesProbabilityAgainstDistance) {
  // Two tables nearly as likely: the near one first; a far one much likelier: it first.
  PolicyOptions o;
  o.temperature = 0.05;
  auto policy = MakeSearchPolicy("expected_time", nullptr, o);
  Rng rng(1);
  SearchContext close_call = Semantic({1, 8}, 0.0, {0.50, 0.52});
  EXPECT_EQ(policy->Next(close_call, &rng), 0);
  SearchContext clear = Semantic({1, 8}, 0.0, {0.20, 0.60});
  EXPECT_EQ(policy->Next(clear, &rng), 1);
  // plsa takes the likeliest whatever the distance.
  auto plsa = MakeSearchPolicy("plsa", nullptr);
  EXPECT_EQ(plsa->Next(close_call, &rng), 1);
}

}  // namespace
}  // namespace seekbench::planning
