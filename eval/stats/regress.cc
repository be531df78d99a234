#include "eval/stats/regress.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/code_version.h"
#include "core/error.h"
#include "core/rng.h"
#include "eval/store/episode_id.h"

namespace seekbench::eval {
namespace {

using nlohmann::json;

std::string Hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// What a deterministic rerun must reproduce; wall-clock time is left out.
std::string RowDigest(const ResultRow& r) {
  std::ostringstream os;
  os.precision(17);
  os << RowStatusName(r.status) << '|' << r.failure_reason << '|' << r.first_correct << '|'
     << (r.time_to_container_s ? *r.time_to_container_s : -1.0) << '|' << r.path_length_m << '|'
     << r.containers_visited << '|' << (r.spl ? *r.spl : -1.0) << '|' << r.collisions << '|'
     << r.replans << '|' << r.sim_time_s << '|' << r.trajectory_hash << '|' << r.query << '|'
     << r.request << '|' << r.target_table << '|' << r.reported_object << '|'
     << (r.reported_distance_m ? *r.reported_distance_m : -1.0) << '|'
     << (r.target_offset_m ? *r.target_offset_m : -1.0) << '|' << r.uncarried_objects << '|'
     << r.uncarried_s;
  for (const auto& stage : {r.found_s, r.picked_s, r.carried_s, r.delivered_s})
    os << '|' << (stage ? *stage : -1.0);
  os << '|' << r.grasp_attempts << '|' << r.drops << '|' << r.arm_collisions << '|' << r.views_taken
     << '|' << r.verification_s << '|' << r.decision;
  const std::string s = os.str();
  return Hex(Fnv1a64(s.data(), s.size()));
}

std::string RowKey(const ResultRow& r) {
  return EpisodeId(r.variant, r.policy, r.seed) + "/q" + std::to_string(r.query_index);
}

void AddMetric(Baseline* b, const std::string& variant, const PolicySummary& s,
               const std::string& name, std::optional<double> value, std::optional<Interval> ci) {
  b->metrics.push_back({variant, s.policy, name, value, ci, s.episodes});
}

std::string Fmt(const std::optional<double>& v) {
  if (!v) return "undefined";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", *v);
  return buf;
}

std::string FmtCi(const std::optional<Interval>& ci) {
  if (!ci) return "";
  return " [" + Fmt(ci->lo) + ", " + Fmt(ci->hi) + "]";
}

}  // namespace

std::map<std::string, double> DefaultTolerance() {
  return {{"success_rate", 0.15}, {"p_first_correct", 0.15},     {"mean_time_to_container_s", 5.0},
          {"mean_spl", 0.1},      {"collisions_per_query", 0.5}, {"replans_per_query", 0.5}};
}

Baseline MakeBaseline(const scenarios::Suite& suite, const std::vector<ResultRow>& rows,
                      const std::map<std::string, double>& tolerance) {
  Baseline b;
  b.suite = suite.name;
  b.code_version = rows.empty() ? CodeVersion() : rows.front().code_version;
  b.tolerance = tolerance;
  for (const auto& v : suite.variants) {
    std::vector<ResultRow> mine;
    for (const auto& r : rows) {
      if (r.variant == v.id) mine.push_back(r);
    }
    for (const auto& s : Summarize(mine, v.scenario.policies)) {
      if (s.episodes == 0) continue;
      AddMetric(&b, v.id, s, "success_rate", s.success_rate, s.success_rate_ci95);
      AddMetric(&b, v.id, s, "p_first_correct", s.p_first_correct, s.p_first_correct_ci95);
      AddMetric(&b, v.id, s, "mean_time_to_container_s", s.mean_time_to_container_s,
                s.mean_time_to_container_ci95);
      AddMetric(&b, v.id, s, "mean_spl", s.mean_spl, s.mean_spl_ci95);
      AddMetric(&b, v.id, s, "collisions_per_query", s.collisions_per_query,
                s.collisions_per_query_ci95);
      AddMetric(&b, v.id, s, "replans_per_query", s.replans_per_query, s.replans_per_query_ci95);
    }
  }
  for (const auto& r : rows) b.rows[RowKey(r)] = RowDigest(r);
  return b;
}

std::string BaselineJson(const Baseline& b) {
  json j;
  j["suite"] = b.suite;
  j["code_version"] = b.code_version;
  j["tolerance"] = b.tolerance;
  j["metrics"] = json::array();
  for (const auto& m : b.metrics) {
    json e = {{"variant", m.variant}, {"policy", m.policy}, {"metric", m.metric}, {"n", m.n}};
    e["value"] = m.value ? json(*m.value) : json(nullptr);
    e["ci95"] = m.ci95 ? json::array({m.ci95->lo, m.ci95->hi}) : json(nullptr);
    j["metrics"].push_back(e);
  }
  j["rows"] = b.rows;
  return j.dump(1) + "\n";
}

Baseline LoadBaseline(const std::string& path) {
  std::ifstream is(path);
  if (!is) {
    throw ConfigError(path + ": no baseline there (write one: seekbench regress --baseline " +
                      path + " DIR --update)");
  }
  Baseline b;
  try {
    const json j = json::parse(is);
    b.suite = j.at("suite").get<std::string>();
    b.code_version = j.at("code_version").get<std::string>();
    b.tolerance = j.at("tolerance").get<std::map<std::string, double>>();
    for (const auto& e : j.at("metrics")) {
      BaselineMetric m;
      m.variant = e.at("variant").get<std::string>();
      m.policy = e.at("policy").get<std::string>();
      m.metric = e.at("metric").get<std::string>();
      m.n = e.at("n").get<int>();
      if (!e.at("value").is_null()) m.value = e.at("value").get<double>();
      if (!e.at("ci95").is_null()) m.ci95 = Interval{e["ci95"][0], e["ci95"][1]};
      b.metrics.push_back(m);
    }
    b.rows = j.at("rows").get<std::map<std::string, std::string>>();
  } catch (const json::exception& e) {
    throw ConfigError(path + ": not a seekbench baseline: " + e.what());
  }
  return b;
}

RegressResult Regress(const Baseline& baseline, const Baseline& current, bool exact) {
  RegressResult out;
  for (const auto& [key, digest] : baseline.rows) {
    const auto it = current.rows.find(key);
    if (it == current.rows.end()) {
      ++out.rows_missing;
      if (out.row_changes.size() < 10) out.row_changes.push_back(key + ": missing");
    } else if (it->second != digest) {
      ++out.rows_changed;
      if (out.row_changes.size() < 10) out.row_changes.push_back(key + ": changed");
    }
  }
  for (const auto& [key, digest] : current.rows) {
    if (!baseline.rows.count(key)) {
      ++out.rows_new;
      if (out.row_changes.size() < 10) out.row_changes.push_back(key + ": new");
    }
  }
  out.identical = out.rows_changed == 0 && out.rows_missing == 0 && out.rows_new == 0;
  bool any_out = false;
  for (const auto& before : baseline.metrics) {
    const BaselineMetric* after = nullptr;
    for (const auto& m : current.metrics) {
      if (m.variant == before.variant && m.policy == before.policy && m.metric == before.metric) {
        after = &m;
      }
    }
    RegressResult::Move move;
    move.before = before;
    // A band for one policy ("ground_truth/p_first_correct") is absolute: beyond it fails even
    // inside the baseline's interval, which a few seeds make wide.
    const auto own = baseline.tolerance.find(before.policy + "/" + before.metric);
    const auto tol = baseline.tolerance.find(before.metric);
    const bool absolute = own != baseline.tolerance.end();
    move.tolerance = absolute ? own->second : tol == baseline.tolerance.end() ? 0.0 : tol->second;
    if (!after) {
      move.after = before;
      move.after.value.reset();
      move.after.ci95.reset();
      move.after.n = 0;
      move.out_of_band = true;
    } else {
      move.after = *after;
      if (before.value.has_value() != after->value.has_value()) {
        move.out_of_band = true;
      } else if (!before.value || *before.value == *after->value) {
        continue;  // unchanged
      } else {
        // Out of band: moved by more than the tolerance and out of the baseline's interval.
        const bool beyond = std::fabs(*after->value - *before.value) > move.tolerance + 1e-12;
        const bool outside = !before.ci95 || *after->value < before.ci95->lo - 1e-12 ||
                             *after->value > before.ci95->hi + 1e-12;
        move.out_of_band = beyond && (absolute || outside);
      }
    }
    any_out = any_out || move.out_of_band;
    out.moves.push_back(move);
  }
  out.passed = exact ? out.identical : !any_out && out.rows_missing == 0;
  return out;
}

std::string FormatRegress(const RegressResult& r, bool exact) {
  std::ostringstream os;
  if (r.identical) {
    os << "identical to the baseline: every row's outcome and trajectory match\n";
  } else {
    os << r.rows_changed << " rows changed, " << r.rows_missing << " missing, " << r.rows_new
       << " new against the baseline";
    os << (exact ? " (exact mode: any change fails)\n" : "; the tolerance bands decide\n");
    for (const auto& c : r.row_changes) os << "  " << c << "\n";
  }
  for (const auto& m : r.moves) {
    os << (m.out_of_band ? "  REGRESSED " : "  moved     ") << m.before.variant << " / "
       << m.before.policy << " / " << m.before.metric << ": " << Fmt(m.before.value)
       << FmtCi(m.before.ci95) << " (n " << m.before.n << ") -> " << Fmt(m.after.value)
       << FmtCi(m.after.ci95) << " (n " << m.after.n << ")";
    if (m.before.value && m.after.value) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), ", %+.3g", *m.after.value - *m.before.value);
      os << buf;
    }
    os << " (tolerance ±" << m.tolerance << " and the baseline's interval)\n";
  }
  os << (r.passed ? "PASS" : "FAIL") << "\n";
  return os.str();
}

std::string RegressJson(const RegressResult& r) {
  json j;
  j["passed"] = r.passed;
  j["identical"] = r.identical;
  j["rows_changed"] = r.rows_changed;
  j["rows_missing"] = r.rows_missing;
  j["rows_new"] = r.rows_new;
  j["row_changes"] = r.row_changes;
  j["moves"] = json::array();
  for (const auto& m : r.moves) {
    json e = {{"variant", m.before.variant},
              {"policy", m.before.policy},
              {"metric", m.before.metric},
              {"tolerance", m.tolerance},
              {"out_of_band", m.out_of_band}};
    e["before"] = m.before.value ? json(*m.before.value) : json(nullptr);
    e["after"] = m.after.value ? json(*m.after.value) : json(nullptr);
    e["after_ci95"] =
        m.after.ci95 ? json::array({m.after.ci95->lo, m.after.ci95->hi}) : json(nullptr);
    j["moves"].push_back(e);
  }
  return j.dump();
}

}  // namespace seekbench::eval
