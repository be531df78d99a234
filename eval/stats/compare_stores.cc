#include "eval/stats/compare_stores.h"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

namespace seekbench::eval {
namespace {

using Key = std::tuple<std::string, std::string, long long, int>;  // scenario, variant, seed, query

// "not_found: 2 tables searched" -> "not_found".
std::string ReasonOf(const ResultRow& r) {
  return r.failure_reason.substr(0, r.failure_reason.find(':'));
}

}  // namespace

std::vector<StoreComparison> CompareStores(const std::vector<ResultRow>& a,
                                           const std::vector<ResultRow>& b) {
  std::vector<std::string> policies;
  for (const auto& r : a) {
    if (std::find(policies.begin(), policies.end(), r.policy) == policies.end()) {
      policies.push_back(r.policy);
    }
  }
  std::vector<StoreComparison> out;
  for (const std::string& policy : policies) {
    std::map<Key, const ResultRow*> in_b;
    for (const auto& r : b) {
      if (r.policy == policy) in_b[{r.scenario, r.variant, r.seed, r.query_index}] = &r;
    }
    if (in_b.empty()) continue;
    StoreComparison c;
    c.policy = policy;
    // Both sides relabelled as policies "a" and "b" of one variant per scenario and variant.
    std::vector<ResultRow> paired;
    for (const auto& r : a) {
      if (r.policy != policy) continue;
      const auto it = in_b.find({r.scenario, r.variant, r.seed, r.query_index});
      if (it == in_b.end()) continue;
      const ResultRow& rb = *it->second;
      if (rb.query != r.query) {
        ++c.mismatched;
        continue;
      }
      const bool sa = r.status == RowStatus::kSuccess, sb = rb.status == RowStatus::kSuccess;
      c.successes_a += sa;
      c.successes_b += sb;
      c.gained += !sa && sb;
      c.lost += sa && !sb;
      if (!sa) ++c.failures[ReasonOf(r)].first;
      if (!sb) ++c.failures[ReasonOf(rb)].second;
      for (const auto* row : {&r, &rb}) {
        ResultRow x = *row;
        x.policy = row == &r ? "a" : "b";
        x.variant = r.scenario + "\n" + r.variant;
        paired.push_back(std::move(x));
      }
    }
    if (paired.empty()) continue;
    c.success = ComparePaired(paired, "b", "a", PairedMetric::kSuccess);
    out.push_back(std::move(c));
  }
  return out;
}

std::string FormatStoreComparison(const std::vector<StoreComparison>& cs, const std::string& a,
                                  const std::string& b) {
  std::ostringstream os;
  os << "a: " << a << "\nb: " << b << "\n";
  for (const StoreComparison& c : cs) {
    const PairedComparison& s = c.success;
    os << std::fixed << std::setprecision(3) << "\n"
       << c.policy << ": " << s.pairs << " queries paired on " << s.seeds << " seeds"
       << (c.mismatched ? " (" + std::to_string(c.mismatched) + " with other queries left out)"
                        : "")
       << "\n  succeeded      a " << c.successes_a << ", b " << c.successes_b << "\n"
       << "  b - a          " << s.mean_difference << " per query, 95% CI [" << s.ci95.lo
       << ", " << s.ci95.hi << "], p " << s.p_value << " (paired sign-flip test)\n"
       << "  queries        " << c.gained << " gained, " << c.lost << " lost";
    if (s.seeds_needed) os << "; " << *s.seeds_needed << " seeds would show a difference this size";
    os << "\n";
    for (const auto& [reason, n] : c.failures) {
      os << "  " << std::left << std::setw(26) << reason << std::right << " a " << std::setw(4)
         << n.first << "  b " << std::setw(4) << n.second << "\n";
    }
  }
  return os.str();
}

std::string StoreComparisonJson(const std::vector<StoreComparison>& cs, const std::string& a,
                                const std::string& b) {
  nlohmann::ordered_json policies = nlohmann::ordered_json::array();
  for (const StoreComparison& c : cs) {
    const PairedComparison& s = c.success;
    nlohmann::ordered_json failures = nlohmann::ordered_json::object();
    for (const auto& [reason, n] : c.failures) failures[reason] = {n.first, n.second};
    policies.push_back({{"policy", c.policy},
                        {"pairs", s.pairs},
                        {"seeds", s.seeds},
                        {"mismatched", c.mismatched},
                        {"successes_a", c.successes_a},
                        {"successes_b", c.successes_b},
                        {"gained", c.gained},
                        {"lost", c.lost},
                        {"success_difference", s.mean_difference},
                        {"success_difference_ci95", {s.ci95.lo, s.ci95.hi}},
                        {"p_value", s.p_value},
                        {"seeds_needed", s.seeds_needed ? nlohmann::ordered_json(*s.seeds_needed)
                                                        : nlohmann::ordered_json(nullptr)},
                        {"failures", failures}});
  }
  return nlohmann::ordered_json{{"a", a}, {"b", b}, {"policies", policies}}.dump();
}

}  // namespace seekbench::eval
