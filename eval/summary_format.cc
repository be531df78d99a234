#include "eval/summary_format.h"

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

constexpr int kColumns = 10;
constexpr std::array<const char*, kColumns> kHeaders = {
    "policy",        "episodes", "success",      "P(first correct)", "mean time to container (s)",
    "mean path (m)", "SPL",      "collisions/q", "loc. error (m)",   "replans/q"};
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

std::string MeanCell(const std::optional<double>& mean) {
  return mean.has_value() ? Fixed(*mean, 1) : kMissing;
}

// The cells of one summary, in kHeaders order; the policy name is left unescaped.
std::array<std::string, kColumns> Cells(const PolicySummary& s) {
  return {s.policy,
          std::to_string(s.episodes),
          RateCell(s.success_rate, s.success_rate_ci95, s.episodes),
          RateCell(s.p_first_correct, s.p_first_correct_ci95, s.episodes),
          s.mean_time_to_container_s && s.mean_time_to_container_ci95
              ? Fixed(*s.mean_time_to_container_s, 1) + " [" +
                    Fixed(s.mean_time_to_container_ci95->lo, 1) + ", " +
                    Fixed(s.mean_time_to_container_ci95->hi, 1) + "]"
              : kMissing,
          MeanCell(s.mean_path_length_m),
          s.mean_spl ? Fixed(*s.mean_spl, 2) : kMissing,
          s.episodes ? Fixed(s.collisions_per_query, 2) : kMissing,
          s.mean_localization_error_m ? Fixed(*s.mean_localization_error_m, 3) : kMissing,
          s.episodes ? Fixed(s.replans_per_query, 2) : kMissing};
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
  out += ", \"mean_time_to_container_ci95\": " + (s.mean_time_to_container_ci95
                                                      ? JsonInterval(*s.mean_time_to_container_ci95)
                                                      : std::string("null"));
  out += ", \"time_samples\": " + std::to_string(s.time_samples);
  out += ", \"mean_path_length_m\": " + JsonNumber(s.mean_path_length_m);
  out += ", \"mean_spl\": " + JsonNumber(s.mean_spl);
  out += ", \"collisions_per_query\": " + (has_rows ? JsonNumber(s.collisions_per_query) : "null");
  out += ", \"mean_localization_error_m\": " + JsonNumber(s.mean_localization_error_m);
  out += ", \"replans_per_query\": " + (has_rows ? JsonNumber(s.replans_per_query) : "null");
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

std::string SummaryMarkdown(const std::vector<PolicySummary>& summaries) {
  std::array<std::string, kColumns> header;
  for (int c = 0; c < kColumns; ++c) header[c] = kHeaders[c];
  std::string out = MarkdownRow(header);
  out += "|:---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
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
