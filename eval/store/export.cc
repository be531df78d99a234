#include "eval/store/export.h"

#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "core/json.h"

namespace seekbench::eval {
namespace {

// One cell: a text, a number, or null (SQL NULL, an empty CSV field).
using Cell = Json;

Cell Text(const std::string& s) { return s; }
Cell Number(double v) { return v; }
Cell Number(long long v) { return v; }
Cell Number(const std::optional<double>& v) { return JsonOrNull(v); }

std::vector<std::pair<const char*, Cell>> Cells(const ResultRow& r) {
  return {{"suite", Text(r.suite)},
          {"scenario", Text(r.scenario)},
          {"variant", Text(r.variant)},
          {"params", Text(r.params)},
          {"scenario_hash", Text(r.scenario_hash)},
          {"seed", Number(r.seed)},
          {"policy", Text(r.policy)},
          {"query_index", Number(static_cast<long long>(r.query_index))},
          {"query", Text(r.query)},
          {"request", Text(r.request)},
          {"target_table", Number(static_cast<long long>(r.target_table))},
          {"code_version", Text(r.code_version)},
          {"privileges", Text(r.privileges)},
          {"status", Text(RowStatusName(r.status))},
          {"failure_reason", Text(r.failure_reason)},
          {"first_correct", Number(static_cast<long long>(r.first_correct))},
          {"time_to_container_s", Number(r.time_to_container_s)},
          {"path_length_m", Number(r.path_length_m)},
          {"containers_visited", Number(static_cast<long long>(r.containers_visited))},
          {"spl", Number(r.spl)},
          {"collisions", Number(static_cast<long long>(r.collisions))},
          {"localization_error_m", Number(r.localization_error_m)},
          {"localization_error_max_m", Number(r.localization_error_max_m)},
          {"replans", Number(static_cast<long long>(r.replans))},
          {"sim_time_s", Number(r.sim_time_s)},
          {"wall_time_s", Number(r.wall_time_s)},
          {"trajectory_hash", Text(r.trajectory_hash)},
          {"semantic_scores", Text(r.semantic_scores)},
          {"fallback", Text(r.fallback)},
          {"reported_object", Text(r.reported_object)},
          {"reported_distance_m", Number(r.reported_distance_m)},
          {"target_offset_m", Number(r.target_offset_m)},
          {"uncarried_objects", Number(static_cast<long long>(r.uncarried_objects))},
          {"uncarried_s", Number(r.uncarried_s)},
          {"found_s", Number(r.found_s)},
          {"picked_s", Number(r.picked_s)},
          {"carried_s", Number(r.carried_s)},
          {"delivered_s", Number(r.delivered_s)},
          {"grasp_attempts", Number(static_cast<long long>(r.grasp_attempts))},
          {"drops", Number(static_cast<long long>(r.drops))},
          {"arm_collisions", Number(static_cast<long long>(r.arm_collisions))},
          {"views_taken", Number(static_cast<long long>(r.views_taken))},
          {"verification_s", Number(r.verification_s)},
          {"decision", Text(r.decision)}};
}

// A cell as CSV writes it: a text as it is, a number in JSON's form, null as nothing.
std::string CsvText(const Cell& cell) {
  if (cell.is_string()) return cell.get<std::string>();
  return cell.is_null() ? "" : DumpJson(cell);
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string RowsCsv(const std::vector<ResultRow>& rows) {
  std::string out;
  bool first = true;
  for (const auto& [name, cell] : Cells(ResultRow{})) {
    out += (first ? "" : ",") + std::string(name);
    first = false;
  }
  out += "\n";
  for (const auto& r : rows) {
    first = true;
    for (const auto& [name, cell] : Cells(r)) {
      out += (first ? "" : ",") + CsvField(CsvText(cell));
      first = false;
    }
    out += "\n";
  }
  return out;
}

std::string RowsJsonl(const std::vector<ResultRow>& rows) {
  std::string out;
  for (const auto& r : rows) {
    Json line = Json::object();
    for (auto& [name, cell] : Cells(r)) line[name] = std::move(cell);
    out += DumpJson(line) + "\n";
  }
  return out;
}

}  // namespace seekbench::eval
