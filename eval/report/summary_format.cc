#include "eval/report/summary_format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/json.h"
#include "eval/report/markdown.h"

namespace seekbench::eval {
namespace {

constexpr int kColumns = 11;
constexpr std::array<const char*, kColumns> kHeaders = {
    "policy",          "episodes",      "success", "P(first correct)", "mean time to container (s)",
    "median time (s)", "mean path (m)", "SPL",     "collisions/q",     "loc. error (m)",
    "replans/q"};
constexpr const char* kMissing = "-";

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

std::string RateCell(double rate, const Interval& ci, int episodes) {
  if (episodes == 0) return kMissing;
  return Fixed(rate, 2) + " [" + Fixed(ci.lo, 2) + ", " + Fixed(ci.hi, 2) + "]";
}

// A mean (or median) with its interval, "-" when there is none.
std::string MeanCell(const std::optional<double>& mean, const std::optional<Interval>& ci,
                     int decimals) {
  if (!mean || !ci) return kMissing;
  return Fixed(*mean, decimals) + " [" + Fixed(ci->lo, decimals) + ", " + Fixed(ci->hi, decimals) +
         "]";
}

// The cells of one summary, in kHeaders order; the policy name is left unescaped.
std::array<std::string, kColumns> Cells(const PolicySummary& s) {
  return {s.policy,
          std::to_string(s.episodes),
          RateCell(s.success_rate, s.success_rate_ci95, s.episodes),
          RateCell(s.p_first_correct, s.p_first_correct_ci95, s.episodes),
          MeanCell(s.mean_time_to_container_s, s.mean_time_to_container_ci95, 1),
          MeanCell(s.median_time_to_container_s, s.median_time_to_container_ci95, 1),
          MeanCell(s.mean_path_length_m, s.mean_path_length_ci95, 1),
          MeanCell(s.mean_spl, s.mean_spl_ci95, 2),
          MeanCell(s.episodes ? std::optional<double>(s.collisions_per_query) : std::nullopt,
                   s.collisions_per_query_ci95, 2),
          MeanCell(s.mean_localization_error_m, s.mean_localization_error_ci95, 3),
          MeanCell(s.episodes ? std::optional<double>(s.replans_per_query) : std::nullopt,
                   s.replans_per_query_ci95, 2)};
}

Json JsonInterval(const Interval& interval) { return Json::array({interval.lo, interval.hi}); }

Json JsonInterval(const std::optional<Interval>& interval) {
  return interval ? JsonInterval(*interval) : Json(nullptr);
}

Json JsonPolicy(const PolicySummary& s) {
  // A rate of no rows is no figure.
  const auto rate = [&s](double v) { return s.episodes > 0 ? Json(v) : Json(nullptr); };
  Json j = Json::object();
  j["policy"] = s.policy;
  j["episodes"] = s.episodes;
  j["successes"] = s.successes;
  j["success_rate"] = rate(s.success_rate);
  j["success_rate_ci95"] = JsonInterval(s.success_rate_ci95);
  j["p_first_correct"] = rate(s.p_first_correct);
  j["p_first_correct_ci95"] = JsonInterval(s.p_first_correct_ci95);
  j["mean_time_to_container_s"] = JsonOrNull(s.mean_time_to_container_s);
  j["mean_time_to_container_ci95"] = JsonInterval(s.mean_time_to_container_ci95);
  j["median_time_to_container_s"] = JsonOrNull(s.median_time_to_container_s);
  j["median_time_to_container_ci95"] = JsonInterval(s.median_time_to_container_ci95);
  j["time_samples"] = s.time_samples;
  j["mean_path_length_m"] = JsonOrNull(s.mean_path_length_m);
  j["mean_path_length_ci95"] = JsonInterval(s.mean_path_length_ci95);
  j["mean_spl"] = JsonOrNull(s.mean_spl);
  j["mean_spl_ci95"] = JsonInterval(s.mean_spl_ci95);
  j["collisions_per_query"] = rate(s.collisions_per_query);
  j["collisions_per_query_ci95"] = JsonInterval(s.collisions_per_query_ci95);
  j["mean_localization_error_m"] = JsonOrNull(s.mean_localization_error_m);
  j["mean_localization_error_ci95"] = JsonInterval(s.mean_localization_error_ci95);
  j["replans_per_query"] = rate(s.replans_per_query);
  j["replans_per_query_ci95"] = JsonInterval(s.replans_per_query_ci95);
  return j;
}

Json SummaryObject(const std::string& suite, const std::vector<PolicySummary>& summaries) {
  Json policies = Json::array();
  for (const PolicySummary& s : summaries) policies.push_back(JsonPolicy(s));
  return {{"suite", suite}, {"policies", std::move(policies)}};
}

std::string MarkdownRow(const std::array<std::string, kColumns>& cells) {
  std::string out = "|";
  for (const std::string& cell : cells) out += " " + cell + " |";
  out += "\n";
  return out;
}

}  // namespace

std::string FormatSummaryTable(const std::vector<PolicySummary>& summaries) {
  std::vector<std::array<std::string, kColumns>> lines;
  lines.reserve(summaries.size() + 1);
  std::array<std::string, kColumns> header;
  for (int c = 0; c < kColumns; ++c) header[c] = kHeaders[c];
  lines.push_back(header);
  for (const PolicySummary& s : summaries) lines.push_back(Cells(s));

  std::array<size_t, kColumns> widths{};
  for (const auto& line : lines) {
    for (int c = 0; c < kColumns; ++c) widths[c] = std::max(widths[c], line[c].size());
  }

  const auto render = [&widths](const std::array<std::string, kColumns>& line) {
    std::string out;
    for (int c = 0; c < kColumns; ++c) {
      const std::string padding(widths[c] - line[c].size(), ' ');
      if (c > 0) out += "  ";
      // The policy name is left-aligned, the numbers right-aligned.
      out += c == 0 ? line[c] + padding : padding + line[c];
    }
    out += "\n";
    return out;
  };

  std::string out = render(lines[0]);
  size_t rule_width = 2 * static_cast<size_t>(kColumns - 1);
  for (const size_t width : widths) rule_width += width;
  out += std::string(rule_width, '-') + "\n";
  for (size_t i = 1; i < lines.size(); ++i) out += render(lines[i]);
  return out;
}

std::string SummaryJson(const std::string& suite, const std::vector<PolicySummary>& summaries) {
  return DumpJson(SummaryObject(suite, summaries));
}

std::string SuiteSummaryJson(const std::string& suite, const std::vector<PolicySummary>& pooled,
                             const std::vector<VariantSummaries>& variants) {
  Json j = SummaryObject(suite, pooled);
  Json list = Json::array();
  for (const VariantSummaries& v : variants) {
    Json policies = Json::array();
    for (const PolicySummary& s : v.summaries) policies.push_back(JsonPolicy(s));
    list.push_back({{"id", v.id},
                    {"params", v.params_json.empty() ? Json::object() : Json::parse(v.params_json)},
                    {"policies", std::move(policies)}});
  }
  j["variants"] = std::move(list);
  return DumpJson(j);
}

std::string SummaryMarkdown(const std::vector<PolicySummary>& summaries) {
  std::array<std::string, kColumns> header;
  for (int c = 0; c < kColumns; ++c) header[c] = kHeaders[c];
  std::string out = MarkdownRow(header);
  out += "|:---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const PolicySummary& s : summaries) {
    std::array<std::string, kColumns> cells = Cells(s);
    cells[0] = MarkdownText(cells[0]);
    out += MarkdownRow(cells);
  }
  return out;
}

void PrintFigures(const std::string& text, const std::string& json, bool as_json,
                  const std::string& json_out) {
  if (!json_out.empty()) WriteFileAtomically(json_out, json + "\n");
  if (as_json) {
    std::cout << json << std::endl;
    std::cerr << text;
  } else {
    std::cout << text;
  }
}

}  // namespace seekbench::eval
