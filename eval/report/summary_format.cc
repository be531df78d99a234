#include "eval/report/summary_format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "core/json.h"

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

std::string JsonInterval(const Interval& interval) {
  return "[" + JsonNumber(interval.lo) + ", " + JsonNumber(interval.hi) + "]";
}

std::string JsonPolicy(const PolicySummary& s) {
  const bool has_rows = s.episodes > 0;
  std::string out = "{";
  out += "\"policy\": " + JsonString(s.policy);
  out += ", \"episodes\": " + std::to_string(s.episodes);
  out += ", \"successes\": " + std::to_string(s.successes);
  out += ", \"success_rate\": " + (has_rows ? JsonNumber(s.success_rate) : "null");
  out += ", \"success_rate_ci95\": " + JsonInterval(s.success_rate_ci95);
  out += ", \"p_first_correct\": " + (has_rows ? JsonNumber(s.p_first_correct) : "null");
  out += ", \"p_first_correct_ci95\": " + JsonInterval(s.p_first_correct_ci95);
  out += ", \"mean_time_to_container_s\": " + JsonNumber(s.mean_time_to_container_s);
  const auto ci = [](const std::optional<Interval>& i) {
    return i ? JsonInterval(*i) : std::string("null");
  };
  out += ", \"mean_time_to_container_ci95\": " + ci(s.mean_time_to_container_ci95);
  out += ", \"median_time_to_container_s\": " + JsonNumber(s.median_time_to_container_s);
  out += ", \"median_time_to_container_ci95\": " + ci(s.median_time_to_container_ci95);
  out += ", \"time_samples\": " + std::to_string(s.time_samples);
  out += ", \"mean_path_length_m\": " + JsonNumber(s.mean_path_length_m);
  out += ", \"mean_path_length_ci95\": " + ci(s.mean_path_length_ci95);
  out += ", \"mean_spl\": " + JsonNumber(s.mean_spl);
  out += ", \"mean_spl_ci95\": " + ci(s.mean_spl_ci95);
  out += ", \"collisions_per_query\": " + (has_rows ? JsonNumber(s.collisions_per_query) : "null");
  out += ", \"collisions_per_query_ci95\": " + ci(s.collisions_per_query_ci95);
  out += ", \"mean_localization_error_m\": " + JsonNumber(s.mean_localization_error_m);
  out += ", \"mean_localization_error_ci95\": " + ci(s.mean_localization_error_ci95);
  out += ", \"replans_per_query\": " + (has_rows ? JsonNumber(s.replans_per_query) : "null");
  out += ", \"replans_per_query_ci95\": " + ci(s.replans_per_query_ci95);
  out += "}";
  return out;
}

// Escapes what would break a Markdown table cell.
std::string MarkdownCell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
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
  std::string out = "{\"suite\": " + JsonString(suite) + ", \"policies\": [";
  for (size_t i = 0; i < summaries.size(); ++i) {
    if (i > 0) out += ", ";
    out += JsonPolicy(summaries[i]);
  }
  out += "]}";
  return out;
}

std::string SuiteSummaryJson(const std::string& suite, const std::vector<PolicySummary>& pooled,
                             const std::vector<VariantSummaries>& variants) {
  std::string out = SummaryJson(suite, pooled);
  out.pop_back();  // the closing brace
  out += ", \"variants\": [";
  for (std::size_t v = 0; v < variants.size(); ++v) {
    out += (v ? ", " : "") + std::string("{\"id\": ") + JsonString(variants[v].id) +
           ", \"params\": " + (variants[v].params_json.empty() ? "{}" : variants[v].params_json) +
           ", \"policies\": [";
    for (std::size_t i = 0; i < variants[v].summaries.size(); ++i) {
      out += (i ? ", " : "") + JsonPolicy(variants[v].summaries[i]);
    }
    out += "]}";
  }
  return out + "]}";
}

std::string SummaryMarkdown(const std::vector<PolicySummary>& summaries) {
  std::array<std::string, kColumns> header;
  for (int c = 0; c < kColumns; ++c) header[c] = kHeaders[c];
  std::string out = MarkdownRow(header);
  out += "|:---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const PolicySummary& s : summaries) {
    std::array<std::string, kColumns> cells = Cells(s);
    cells[0] = MarkdownCell(cells[0]);
    out += MarkdownRow(cells);
  }
  return out;
}

void PrintFigures(const std::string& text, const std::string& json, bool as_json,
                  const std::string& json_out) {
  if (!json_out.empty()) std::ofstream(json_out) << json << "\n";
  if (as_json) {
    std::cout << json << std::endl;
    std::cerr << text;
  } else {
    std::cout << text;
  }
}

}  // namespace seekbench::eval
