#include "eval/report/outcomes.h"

#include <cstdio>
#include <set>

#include "eval/report/markdown.h"
#include "eval/stats/stats.h"

namespace seekbench::eval {
namespace {

std::string Fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string Share(int n, int of) { return Fixed(of > 0 ? static_cast<double>(n) / of : 0.0); }

// Per policy, in the order the policies first appear in `rows`: `add(row, &summary)` each row.
template <class Summary, class Add>
std::vector<std::pair<std::string, Summary>> ByPolicy(const std::vector<ResultRow>& rows, Add add) {
  std::vector<std::pair<std::string, Summary>> out;
  std::map<std::string, std::size_t> index;
  for (const ResultRow& r : rows) {
    auto [it, fresh] = index.emplace(r.policy, out.size());
    if (fresh) out.emplace_back(r.policy, Summary{});
    add(r, &out[it->second].second);
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::string, Outcomes>> OutcomesByPolicy(const std::vector<ResultRow>& rows) {
  return ByPolicy<Outcomes>(rows, [](const ResultRow& r, Outcomes* o) {
    ++o->queries;
    if (r.status == RowStatus::kSuccess) {
      ++o->successes;
    } else {
      ++o->failures[r.failure_reason.empty() ? "unknown" : r.failure_reason];
    }
  });
}

void WriteOutcomes(std::ostream& os, const std::vector<ResultRow>& rows) {
  os << "## Outcomes\n\n";
  const auto by_policy = OutcomesByPolicy(rows);
  if (by_policy.empty()) {
    os << "None.\n\n";
    return;
  }
  std::set<std::string> reasons;
  for (const auto& [policy, o] : by_policy)
    for (const auto& [reason, n] : o.failures) reasons.insert(reason);
  os << "How each policy's queries ended, over every variant: the count and share of queries.\n\n"
     << "| policy | queries | success [95% Wilson] |";
  for (const auto& reason : reasons) os << " " << MarkdownText(reason) << " |";
  os << "\n|---|---|---|";
  for (std::size_t i = 0; i < reasons.size(); ++i) os << "---|";
  os << "\n";
  for (const auto& [policy, o] : by_policy) {
    const Interval ci = WilsonInterval(o.successes, o.queries);
    os << "| " << MarkdownText(policy) << " | " << o.queries << " | " << o.successes << " ("
       << Share(o.successes, o.queries) << ") [" << Fixed(ci.lo) << ", " << Fixed(ci.hi) << "] |";
    for (const auto& reason : reasons) {
      const auto it = o.failures.find(reason);
      const int n = it == o.failures.end() ? 0 : it->second;
      os << " " << n << " (" << Share(n, o.queries) << ") |";
    }
    os << "\n";
  }
  os << "\n";
}

std::vector<std::pair<std::string, VerificationOutcomes>> VerificationByPolicy(
    const std::vector<ResultRow>& rows) {
  return ByPolicy<VerificationOutcomes>(rows, [](const ResultRow& r, VerificationOutcomes* v) {
    ++v->queries;
    v->visits += r.containers_visited;
    v->views += r.views_taken;
    v->seconds += r.verification_s;
    ++v->decisions[r.decision];
  });
}

void WriteVerification(std::ostream& os, const std::vector<ResultRow>& rows) {
  os << "## Verification\n\n";
  const auto by_policy = VerificationByPolicy(rows);
  if (by_policy.empty()) {
    os << "None.\n\n";
    return;
  }
  os << "Per table visit, the frames inspected and the sim seconds from arrival to the verdict "
        "(other views' drives included); and the verdict of the last visit of the target's "
        "table, per query (never: not visited, or no verdict).\n\n"
     << "| policy | visits | views per visit | verification s per visit | found | absent | "
        "undecided | never |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& [policy, v] : by_policy) {
    auto count = [&](const char* d) {
      const auto it = v.decisions.find(d);
      const int n = it == v.decisions.end() ? 0 : it->second;
      return std::to_string(n) + " (" + Share(n, v.queries) + ")";
    };
    os << "| " << MarkdownText(policy) << " | " << v.visits << " | "
       << (v.visits ? Fixed(static_cast<double>(v.views) / v.visits) : "-") << " | "
       << (v.visits ? Fixed(v.seconds / v.visits) : "-") << " | " << count("found") << " | "
       << count("absent") << " | " << count("undecided") << " | " << count("") << " |\n";
  }
  os << "\n";
}

}  // namespace seekbench::eval
