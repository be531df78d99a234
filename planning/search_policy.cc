#include "planning/search_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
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
// explores the nearest frontier whenever no found table is left to inspect (the explore behaviour,
// behaviours.h), so this is frontier-based exploration that inspects any table as soon as it is
// found.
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
  std::vector<std::string> privileges() const override {
    return DeclaredPrivileges("ground_truth");
  }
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

// The policies that rank by the PLSA's semantic memory. Where it cannot rank (an empty
// request, no known word, no table seen), they ask their fallback and say why in ctx.note.
class InformedPolicy : public SearchPolicy {
 public:
  explicit InformedPolicy(const PolicyOptions& options)
      : options_(options), fallback_(MakeSearchPolicy(options.fallback, nullptr)) {}
  int Fallback(const SearchContext& ctx, Rng* rng, const std::string& why) {
    if (ctx.note) *ctx.note = fallback_->name() + " (" + why + ")";
    return fallback_->Next(ctx, rng);
  }

 protected:
  // Unvisited tables with a similarity, as (SS, table); empty with why_not set otherwise.
  std::vector<std::pair<double, int>> Scored(const SearchContext& ctx, std::string* why_not) {
    std::vector<std::pair<double, int>> out;
    if (!ctx.no_similarity.empty()) {
      *why_not = ctx.no_similarity;
      return out;
    }
    if (!ctx.similarity) {
      *why_not = "no semantic model";
      return out;
    }
    for (int k : ctx.unvisited) {
      if (const auto s = ctx.similarity(k)) out.emplace_back(*s, k);
    }
    if (out.empty()) *why_not = "no table left with labels in the semantic memory";
    return out;
  }
  PolicyOptions options_;
  std::unique_ptr<SearchPolicy> fallback_;
};

// The thesis' oracle: the table whose semantic vector is nearest the query's.
class PlsaPolicy final : public InformedPolicy {
 public:
  using InformedPolicy::InformedPolicy;
  std::string name() const override { return "plsa"; }
  int Next(const SearchContext& ctx, Rng* rng) override {
    std::string why;
    const auto scored = Scored(ctx, &why);
    if (scored.empty()) return Fallback(ctx, rng, why);
    return std::max_element(scored.begin(), scored.end(),
                            [](const auto& a, const auto& b) { return a.first < b.first; })
        ->second;
  }
};

// Direct matching (ch. 4 Table 2): the most query words among the table's labels; ties at
// random, as a robot without semantics has nothing better.
class PlsaDirectPolicy final : public InformedPolicy {
 public:
  using InformedPolicy::InformedPolicy;
  std::string name() const override { return "plsa_direct"; }
  int Next(const SearchContext& ctx, Rng* rng) override {
    if (ctx.empty_request) return Fallback(ctx, rng, "empty request");
    std::vector<int> best;
    int best_score = std::numeric_limits<int>::min();
    for (int k : ctx.unvisited) {
      const auto s = ctx.direct_match ? ctx.direct_match(k) : std::nullopt;
      if (!s || *s < best_score) continue;
      if (*s > best_score) best.clear(), best_score = *s;
      best.push_back(k);
    }
    if (best.empty()) return Fallback(ctx, rng, "no table left that the robot has pictures of");
    return best[rng->UniformInt(0, static_cast<int>(best.size()) - 1)];
  }
};

// Beyond the thesis: SS as a probability, and the order that minimizes the expected time to
// reach the right table.
class ExpectedTimePolicy final : public InformedPolicy {
 public:
  using InformedPolicy::InformedPolicy;
  std::string name() const override { return "expected_time"; }
  int Next(const SearchContext& ctx, Rng* rng) override {
    std::string why;
    const auto scored = Scored(ctx, &why);
    if (scored.empty()) return Fallback(ctx, rng, why);
    // A table without pictures is as likely as the average one with.
    double mean = 0;
    for (const auto& [s, k] : scored) mean += s;
    mean /= static_cast<double>(scored.size());
    std::vector<double> logit;
    for (int k : ctx.unvisited) {
      const auto it =
          std::find_if(scored.begin(), scored.end(), [k](const auto& e) { return e.second == k; });
      logit.push_back((it == scored.end() ? mean : it->first) / options_.temperature);
    }
    const double top = *std::max_element(logit.begin(), logit.end());
    std::vector<double> p;
    for (double l : logit) p.push_back(std::exp(l - top));
    const double sum = std::accumulate(p.begin(), p.end(), 0.0);
    for (double& x : p) x /= sum;
    return ExpectedTimeOrder(ctx, p, options_).front();
  }
};

}  // namespace

const std::vector<std::string>& SearchPolicyNames() {
  static const std::vector<std::string> kNames = {
      "random", "tsp", "frontier", "plsa", "plsa_direct", "expected_time", "ground_truth"};
  return kNames;
}

bool IsInformedPolicy(const std::string& name) {
  return name == "plsa" || name == "plsa_direct" || name == "expected_time";
}

std::vector<std::string> DeclaredPrivileges(const std::string& name) {
  const auto& names = SearchPolicyNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown policy '" + name + "' (known: " + known + ")");
  }
  if (name == "ground_truth") return {"ground_truth_container"};
  return {};
}

std::unique_ptr<SearchPolicy> MakeSearchPolicy(const std::string& name,
                                               const Privileged* privileged,
                                               const PolicyOptions& options) {
  if (privileged && DeclaredPrivileges(name).empty()) {
    throw std::invalid_argument("policy '" + name +
                                "' declares no privilege, so it gets no privileged interface");
  }
  if (name == "random") return std::make_unique<RandomPolicy>();
  if (name == "tsp") return std::make_unique<TspPolicy>();
  if (name == "frontier") return std::make_unique<FrontierPolicy>();
  if (IsInformedPolicy(name)) {
    if (IsInformedPolicy(options.fallback) || options.fallback == "ground_truth") {
      throw std::invalid_argument("policy '" + name + "': fallback '" + options.fallback +
                                  "' must be random, tsp or frontier");
    }
    if (!(options.temperature > 0)) {
      throw std::invalid_argument("policy '" + name + "': temperature must be > 0");
    }
    if (name == "plsa") return std::make_unique<PlsaPolicy>(options);
    if (name == "plsa_direct") return std::make_unique<PlsaDirectPolicy>(options);
    return std::make_unique<ExpectedTimePolicy>(options);
  }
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

std::vector<int> ExpectedTimeOrder(const SearchContext& ctx, const std::vector<double>& p,
                                   const PolicyOptions& options) {
  const int n = static_cast<int>(ctx.unvisited.size());
  if (n == 0) throw std::invalid_argument("ExpectedTimeOrder: no tables left");
  if (static_cast<int>(p.size()) != n)
    throw std::invalid_argument("ExpectedTimeOrder: one probability per unvisited table");
  // Leg times; an unreachable leg costs a day rather than infinity (0 x inf is not a number).
  const double v = options.travel_speed_mps;
  auto finite = [](double d) { return std::isfinite(d) ? d : 86400.0; };
  std::vector<double> t0(n);
  std::vector<std::vector<double>> t(n, std::vector<double>(n, 0.0));
  for (int i = 0; i < n; ++i) {
    t0[i] = finite(ctx.path_from_robot(ctx.unvisited[i]) / v);
    for (int j = 0; j < n; ++j) {
      if (i != j)
        t[i][j] =
            options.inspection_s + finite(ctx.path_between(ctx.unvisited[i], ctx.unvisited[j]) / v);
    }
  }
  std::vector<int> order;  // indices into ctx.unvisited
  if (n <= 12) {
    // best[mask][j]: least expected-time contribution of the legs visiting `mask`, ending at j.
    // A leg into j after `mask` costs its time x P(the object is not in mask).
    const int full = 1 << n;
    std::vector<double> mass(full, 0.0);
    for (int mask = 1; mask < full; ++mask) {
      const int low = __builtin_ctz(mask);
      mass[mask] = mass[mask & (mask - 1)] + p[low];
    }
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<std::vector<double>> best(full, std::vector<double>(n, inf));
    std::vector<std::vector<int>> prev(full, std::vector<int>(n, -1));
    for (int j = 0; j < n; ++j) best[1 << j][j] = t0[j];
    for (int mask = 1; mask < full; ++mask) {
      const double left = std::max(0.0, 1.0 - mass[mask]);
      for (int i = 0; i < n; ++i) {
        if (!(mask & (1 << i)) || best[mask][i] == inf) continue;
        for (int j = 0; j < n; ++j) {
          if (mask & (1 << j)) continue;
          const double c = best[mask][i] + left * t[i][j];
          if (c < best[mask | (1 << j)][j]) {
            best[mask | (1 << j)][j] = c;
            prev[mask | (1 << j)][j] = i;
          }
        }
      }
    }
    int end = 0;
    for (int j = 1; j < n; ++j) {
      if (best[full - 1][j] < best[full - 1][end]) end = j;
    }
    for (int mask = full - 1, i = end; i != -1;) {
      order.push_back(i);
      const int before = prev[mask][i];
      mask &= ~(1 << i);
      i = before;
    }
    std::reverse(order.begin(), order.end());
  } else {
    auto expected = [&](const std::vector<int>& o) {
      double e = 0, left = 1.0;
      for (std::size_t k = 0; k < o.size(); ++k) {
        e += left * (k == 0 ? t0[o[0]] : t[o[k - 1]][o[k]]);
        left -= p[o[k]];
      }
      return e;
    };
    // Greedy: the most probability per second of travel next, then adjacent swaps.
    std::vector<bool> used(n, false);
    for (int k = 0; k < n; ++k) {
      int pick = -1;
      double ratio = -1;
      for (int j = 0; j < n; ++j) {
        if (used[j]) continue;
        const double leg = order.empty() ? t0[j] : t[order.back()][j];
        const double r = p[j] / std::max(leg, 1e-6);
        if (r > ratio) ratio = r, pick = j;
      }
      used[pick] = true;
      order.push_back(pick);
    }
    for (bool improved = true; improved;) {
      improved = false;
      for (int k = 0; k + 1 < n; ++k) {
        std::vector<int> swapped = order;
        std::swap(swapped[k], swapped[k + 1]);
        if (expected(swapped) < expected(order) - 1e-9) order = swapped, improved = true;
      }
    }
  }
  std::vector<int> tables;
  for (int i : order) tables.push_back(ctx.unvisited[i]);
  return tables;
}

}  // namespace seekbench::planning
