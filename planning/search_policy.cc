#include "planning/search_policy.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace seekbench::planning {
namespace {

class RandomPolicy final : public SearchPolicy {
 public:
  std::string name() const override { return "random"; }
  int Next(const SearchContext& ctx, Rng* rng) override {
    return ctx.unvisited[rng->UniformInt(0, static_cast<int>(ctx.unvisited.size()) - 1)];
  }
};

class TspPolicy final : public SearchPolicy {
 public:
  std::string name() const override { return "tsp"; }
  int Next(const SearchContext& ctx, Rng*) override { return ShortestTour(ctx).front(); }
};

// Yamauchi's greedy rule: the nearest. Where the map lacks its containers the executive
// explores the nearest frontier whenever no found table is left to inspect (agent_explore.cc),
// so this is frontier-based exploration that inspects any table as soon as it is found.
class FrontierPolicy final : public SearchPolicy {
 public:
  std::string name() const override { return "frontier"; }
  int Next(const SearchContext& ctx, Rng*) override {
    int best = ctx.unvisited.front();
    double best_d = std::numeric_limits<double>::infinity();
    for (int k : ctx.unvisited) {
      const double d = ctx.path_from_robot(k);
      if (d < best_d) best_d = d, best = k;
    }
    return best;
  }
};

class GroundTruthPolicy final : public SearchPolicy {
 public:
  explicit GroundTruthPolicy(const Privileged* p) : privileged_(p) {}
  std::string name() const override { return "ground_truth"; }
  std::vector<std::string> privileges() const override { return {"ground_truth_container"}; }
  int Next(const SearchContext& ctx, Rng*) override {
    const auto target = privileged_->TargetTable(ctx.query);
    if (target &&
        std::find(ctx.unvisited.begin(), ctx.unvisited.end(), *target) != ctx.unvisited.end()) {
      return *target;
    }
    return ShortestTour(ctx).front();  // e.g. a misrecognition made it miss the right one
  }

 private:
  const Privileged* privileged_;
};

}  // namespace

const std::vector<std::string>& SearchPolicyNames() {
  static const std::vector<std::string> kNames = {"random", "tsp", "frontier", "ground_truth"};
  return kNames;
}

std::unique_ptr<SearchPolicy> MakeSearchPolicy(const std::string& name,
                                               const Privileged* privileged) {
  if (name == "random") return std::make_unique<RandomPolicy>();
  if (name == "tsp") return std::make_unique<TspPolicy>();
  if (name == "frontier") return std::make_unique<FrontierPolicy>();
  if (name == "ground_truth") {
    if (!privileged)
      throw std::invalid_argument("policy 'ground_truth' needs the privileged interface");
    return std::make_unique<GroundTruthPolicy>(privileged);
  }
  std::string known;
  for (const auto& n : SearchPolicyNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown policy '" + name + "' (known: " + known + ")");
}

std::vector<int> ShortestTour(const SearchContext& ctx) {
  const int n = static_cast<int>(ctx.unvisited.size());
  if (n == 0) throw std::invalid_argument("ShortestTour: no tables left");
  if (n > 16) throw std::invalid_argument("ShortestTour: more than 16 tables");
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, 0.0));
  std::vector<double> d0(n);
  for (int i = 0; i < n; ++i) {
    d0[i] = ctx.path_from_robot(ctx.unvisited[i]);
    for (int j = 0; j < n; ++j) {
      if (i != j) d[i][j] = ctx.path_between(ctx.unvisited[i], ctx.unvisited[j]);
    }
  }
  // best[mask][i]: shortest path from the robot visiting `mask`, ending at i.
  const int full = 1 << n;
  std::vector<std::vector<double>> best(full, std::vector<double>(n, inf));
  std::vector<std::vector<int>> prev(full, std::vector<int>(n, -1));
  for (int i = 0; i < n; ++i) best[1 << i][i] = d0[i];
  for (int mask = 1; mask < full; ++mask) {
    for (int i = 0; i < n; ++i) {
      if (!(mask & (1 << i)) || best[mask][i] == inf) continue;
      for (int j = 0; j < n; ++j) {
        if (mask & (1 << j)) continue;
        const int next = mask | (1 << j);
        const double c = best[mask][i] + d[i][j];
        if (c < best[next][j]) {
          best[next][j] = c;
          prev[next][j] = i;
        }
      }
    }
  }
  int end = 0;
  for (int i = 1; i < n; ++i) {
    if (best[full - 1][i] < best[full - 1][end]) end = i;
  }
  std::vector<int> order;
  for (int mask = full - 1, i = end; i != -1;) {
    order.push_back(ctx.unvisited[i]);
    const int p = prev[mask][i];
    mask &= ~(1 << i);
    i = p;
  }
  std::reverse(order.begin(), order.end());
  return order;
}

}  // namespace seekbench::planning
