#include "eval/stats/paired.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "core/rng.h"

namespace seekbench::eval {
namespace {

using Key = std::tuple<std::string, long long, int>;  // variant, seed, query

std::optional<double> Value(const ResultRow& r, PairedMetric metric) {
  switch (metric) {
    case PairedMetric::kTimeToContainer:
      return r.time_to_container_s;
    case PairedMetric::kFirstCorrect:
      return r.first_correct ? 1.0 : 0.0;
    case PairedMetric::kSuccess:
      return r.status == RowStatus::kSuccess ? 1.0 : 0.0;
  }
  return std::nullopt;
}

}  // namespace

const char* PairedMetricName(PairedMetric metric) {
  switch (metric) {
    case PairedMetric::kTimeToContainer:
      return "time_to_container_s";
    case PairedMetric::kFirstCorrect:
      return "first_correct";
    case PairedMetric::kSuccess:
      return "success";
  }
  return "?";
}

double SignFlipPValue(const std::vector<double>& differences, int exact_limit, int resamples) {
  std::vector<double> d;
  for (double x : differences) {
    if (x != 0.0) d.push_back(std::fabs(x));
  }
  if (d.empty()) return 1.0;
  double observed = 0.0;
  for (double x : differences) observed += x;
  observed = std::fabs(observed);
  const double eps = 1e-9 * (1.0 + observed);
  const int n = static_cast<int>(d.size());
  if (n <= exact_limit) {
    long long extreme = 0;
    const long long total = 1LL << n;
    for (long long mask = 0; mask < total; ++mask) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += (mask >> i & 1) ? -d[i] : d[i];
      if (std::fabs(sum) >= observed - eps) ++extreme;
    }
    return static_cast<double>(extreme) / static_cast<double>(total);
  }
  Rng rng(20261216);
  long long extreme = 0;
  for (int r = 0; r < resamples; ++r) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += rng.UniformInt(0, 1) ? -d[i] : d[i];
    if (std::fabs(sum) >= observed - eps) ++extreme;
  }
  return static_cast<double>(extreme + 1) / static_cast<double>(resamples + 1);
}

PairedComparison ComparePaired(const std::vector<ResultRow>& rows, const std::string& a,
                               const std::string& b, PairedMetric metric) {
  if (a == b) throw std::invalid_argument("ComparePaired: a policy against itself ('" + a + "')");
  std::map<Key, double> va, vb;
  for (const auto& r : rows) {
    if (r.policy != a && r.policy != b) continue;
    const auto v = Value(r, metric);
    if (!v) continue;
    (r.policy == a ? va : vb)[{r.variant, r.seed, r.query_index}] = *v;
  }
  PairedComparison c;
  c.a = a;
  c.b = b;
  c.metric = metric;
  std::vector<double> d;
  std::set<std::pair<std::string, long long>> seeds;
  for (const auto& [key, x] : va) {
    const auto it = vb.find(key);
    if (it == vb.end()) continue;
    d.push_back(x - it->second);
    seeds.insert({std::get<0>(key), std::get<1>(key)});
  }
  c.pairs = static_cast<int>(d.size());
  c.seeds = static_cast<int>(seeds.size());
  if (d.empty()) return c;
  double sum = 0.0;
  for (double x : d) sum += x;
  c.mean_difference = sum / c.pairs;
  double ss = 0.0;
  for (double x : d) ss += (x - c.mean_difference) * (x - c.mean_difference);
  c.sd_difference = c.pairs > 1 ? std::sqrt(ss / (c.pairs - 1)) : 0.0;
  c.ci95 = BootstrapMeanInterval(d);
  c.p_value = SignFlipPValue(d);
  if (std::fabs(c.mean_difference) > 1e-12) {
    constexpr double kZ = 1.959963984540054 + 0.8416212335729143;  // alpha 0.05, power 0.8
    const double n_pairs = std::pow(kZ * c.sd_difference / c.mean_difference, 2.0);
    const double pairs_per_seed = static_cast<double>(c.pairs) / c.seeds;
    c.seeds_needed = std::max(1LL, static_cast<long long>(std::ceil(n_pairs / pairs_per_seed)));
  }
  return c;
}

std::vector<PairedComparison> CompareAll(const std::vector<ResultRow>& rows,
                                         const std::vector<std::string>& policy_order) {
  std::vector<std::string> policies = policy_order;
  std::set<std::string> present;
  for (const auto& r : rows) present.insert(r.policy);
  for (const auto& p : present) {
    if (std::find(policies.begin(), policies.end(), p) == policies.end()) policies.push_back(p);
  }
  policies.erase(std::remove_if(policies.begin(), policies.end(),
                                [&](const std::string& p) { return !present.count(p); }),
                 policies.end());
  std::vector<PairedComparison> out;
  for (PairedMetric metric :
       {PairedMetric::kTimeToContainer, PairedMetric::kFirstCorrect, PairedMetric::kSuccess}) {
    for (std::size_t i = 0; i < policies.size(); ++i) {
      for (std::size_t j = i + 1; j < policies.size(); ++j) {
        // Against ground_truth the difference is the regret: policy minus the bound.
        const bool gt_first = policies[i] == "ground_truth";
        const std::string& a = gt_first ? policies[j] : policies[i];
        const std::string& b = gt_first ? policies[i] : policies[j];
        PairedComparison c = ComparePaired(rows, a, b, metric);
        if (c.pairs > 0) out.push_back(std::move(c));
      }
    }
  }
  return out;
}

}  // namespace seekbench::eval
