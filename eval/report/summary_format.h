#pragma once
/// Renderings of per-policy summaries: a plain-text table for the terminal, one JSON object for
/// machines, and a GitHub Markdown table for reports.
///
/// Columns everywhere: policy, episodes, then every rate with its 95% Wilson interval and every
/// mean or median with its 95% seeded bootstrap interval (no bare means): success, P(first
/// correct), mean and median time to container (s), mean path (m), SPL, collisions, localization
/// error, replans per query. A value that is missing (no rows, or no row with a time) is shown
/// as `-` in the tables and as null in JSON.

#include <string>
#include <vector>

#include "eval/stats/stats.h"

namespace seekbench::eval {

/// An aligned plain-text table, one line per summary after a header and a rule, each line
/// ending in '\n'.

std::string FormatSummaryTable(const std::vector<PolicySummary>& summaries);

/// Exactly one JSON object on one line (no trailing newline, core/json.h's DumpJson):
/// {"suite": ..., "policies": [{"policy", "episodes", "successes", "success_rate",
/// "success_rate_ci95": [lo, hi], "p_first_correct", "p_first_correct_ci95": [lo, hi],
/// "mean_time_to_container_s", "time_samples", "mean_path_length_m"}, ...]}.
/// Numbers are written in their shortest round-trip form; rates of a policy with no rows, absent
/// means and non-finite numbers are null.
std::string SummaryJson(const std::string& suite, const std::vector<PolicySummary>& summaries);

/// One suite variant's summaries.
struct VariantSummaries {
  std::string id;
  std::string params_json;  // "" without a sweep
  std::vector<PolicySummary> summaries;
};

/// SummaryJson over all variants pooled, plus "variants": [{"id", "params", "policies"}].
std::string SuiteSummaryJson(const std::string& suite, const std::vector<PolicySummary>& pooled,
                             const std::vector<VariantSummaries>& variants);

/// A GitHub Markdown table, each line ending in '\n'; policy names as MarkdownText.
std::string SummaryMarkdown(const std::vector<PolicySummary>& summaries);

/// A bench verb's output: `json` to `json_out` when named; on stdout `json` (with `text` on
/// stderr) when `as_json`, else `text`.
void PrintFigures(const std::string& text, const std::string& json, bool as_json,
                  const std::string& json_out);

}  // namespace seekbench::eval
