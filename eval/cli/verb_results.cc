// Verbs over a results folder: report, export, merge, regress, compare.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "core/atomic_file.h"
#include "core/code_version.h"
#include "core/error.h"
#include "eval/cli/verbs.h"
#include "eval/episode/load.h"
#include "eval/report/report.h"
#include "eval/report/summary_format.h"
#include "eval/stats/compare_stores.h"
#include "eval/stats/regress.h"
#include "eval/stats/stats.h"
#include "eval/store/episode_id.h"
#include "eval/store/export.h"
#include "eval/store/result_store.h"

namespace seekbench::eval {
namespace fs = std::filesystem;

namespace {

ResultStore OpenExisting(const std::string& dir) {
  const std::string path = dir + "/results.sqlite";
  if (!fs::is_regular_file(path)) {
    throw ConfigError(path + ": no result store there (is " + dir + " a results folder?)");
  }
  return ResultStore::Open(path);
}

std::string Slurp(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

// The code version a report covers: `wanted`, else this build's if stored, else the newest.
std::string PickCodeVersion(const std::map<std::string, int>& per_version,
                            const std::string& wanted, const std::string& latest) {
  std::set<std::string> versions;
  for (const auto& [version, n] : per_version) versions.insert(version);
  if (!wanted.empty()) {
    if (!versions.count(wanted)) {
      std::string list;
      for (const auto& v : versions) list += (list.empty() ? "" : ", ") + v;
      throw ConfigError("--code-version '" + wanted + "': the store holds {" + list + "}");
    }
    return wanted;
  }
  if (versions.count(CodeVersion())) return CodeVersion();
  if (versions.empty()) return CodeVersion();
  // The one whose rows were written last.
  return latest.empty() ? *versions.rbegin() : latest;
}

// The suite's rows of one code version (see PickCodeVersion), saying which others exist.
std::vector<ResultRow> SuiteRows(const std::string& dir, const scenarios::Suite& suite,
                                 const std::string& wanted, std::string* version) {
  const ResultStore store = OpenExisting(dir);
  const std::vector<ResultRow> all = store.Rows(suite.name);
  *version = PickCodeVersion(store.EpisodesPerCodeVersion(suite.name), wanted,
                             store.LatestCodeVersion(suite.name));
  std::vector<ResultRow> rows;
  std::set<std::string> others;
  for (const auto& r : all) {
    if (r.code_version == *version) {
      rows.push_back(r);
    } else {
      others.insert(r.code_version);
    }
  }
  for (const auto& v : others) {
    std::cerr << "seekbench: the store also holds rows of code version '" << v
              << "' (left out; --code-version " << v << " takes them)\n";
  }
  return rows;
}

}  // namespace

int ReportVerb(const ResultsArgs& a) {
  const scenarios::Suite suite = LoadResultsSuite(a.dir);
  std::string version;
  const std::vector<ResultRow> rows = SuiteRows(a.dir, suite, a.code_version, &version);
  if (a.videos < 0) throw ConfigError("--videos must be >= 0, not " + std::to_string(a.videos));
  // The first episodes in the report's order, each replayed from its log into a small video.
  std::set<std::tuple<std::string, std::string, long long>> episodes;
  for (const auto& r : rows) episodes.insert({r.variant, r.policy, r.seed});
  int made = 0;
  for (const auto& [variant, policy, seed] : episodes) {
    if (made >= a.videos) break;
    const std::string id = EpisodeId(variant, policy, seed);
    if (!fs::exists(a.dir + "/episodes/" + id + ".replay")) continue;
    VideoArgs v;
    v.dir = a.dir;
    v.episode = id;
    v.out = a.dir + "/episodes/" + id + ".mp4";
    v.speed = 4.0;
    v.width = 640;
    v.height = 360;
    VideoVerb(v);
    ++made;
  }
  if (made < a.videos) {
    std::cerr << "seekbench: " << made << " of " << a.videos
              << " videos made (the other episodes have no replay log)\n";
  }
  WriteReport(a.dir, suite, rows);
  PrintSuiteSummary(suite, rows, a.json);
  std::cerr << "seekbench: " << rows.size() << " rows of code version '" << version
            << "'; report in " << a.dir << "/report.md\n";
  return 0;
}

namespace {

// A results folder's rows of one code version (this build's if stored, else the newest), read
// from its store alone: a folder another build wrote may hold settings this build does not
// know. Its suite's name in `suite`.
std::vector<ResultRow> StoredRows(const std::string& dir, std::string* suite,
                                  std::string* version) {
  const ResultStore store = OpenExisting(dir);
  const std::vector<ResultRow> all = store.AllRows();
  std::set<std::string> suites;
  for (const auto& r : all) suites.insert(r.suite);
  if (suites.size() != 1) {
    throw ConfigError(dir + "/results.sqlite: " + std::to_string(suites.size()) +
                      " suites stored; compare takes a folder of one suite");
  }
  *suite = *suites.begin();
  *version =
      PickCodeVersion(store.EpisodesPerCodeVersion(*suite), "", store.LatestCodeVersion(*suite));
  std::vector<ResultRow> rows;
  for (const auto& r : all) {
    if (r.code_version == *version) rows.push_back(r);
  }
  return rows;
}

}  // namespace

int CompareVerb(const CompareArgs& a) {
  std::string suite_a, suite_b, version_a, version_b;
  const std::vector<ResultRow> rows_a = StoredRows(a.a, &suite_a, &version_a);
  const std::vector<ResultRow> rows_b = StoredRows(a.b, &suite_b, &version_b);
  if (suite_a != suite_b) {
    throw ConfigError(a.b + ": results of suite '" + suite_b + "', but " + a.a + " holds suite '" +
                      suite_a + "'");
  }
  const std::vector<StoreComparison> c = CompareStores(rows_a, rows_b);
  if (c.empty()) throw ConfigError(a.b + ": no policy's queries in common with " + a.a);
  const std::string name_a = a.a + " (code " + version_a + ")";
  const std::string name_b = a.b + " (code " + version_b + ")";
  std::cout << (a.json ? StoreComparisonJson(c, name_a, name_b) + "\n"
                       : FormatStoreComparison(c, name_a, name_b));
  return 0;
}

int RegressVerb(const RegressArgs& a) {
  const scenarios::Suite suite = LoadResultsSuite(a.dir);
  std::string version;
  const std::vector<ResultRow> rows = SuiteRows(a.dir, suite, a.code_version, &version);
  if (rows.empty()) throw ConfigError(a.dir + ": no rows of suite '" + suite.name + "' to compare");
  std::optional<Baseline> old;
  if (fs::exists(a.baseline) || !a.update) old = LoadBaseline(a.baseline);
  if (old && old->suite != suite.name) {
    throw ConfigError(a.baseline + ": a baseline of suite '" + old->suite + "', but " + a.dir +
                      " ran suite '" + suite.name + "'");
  }
  const Baseline current = MakeBaseline(suite, rows, old ? old->tolerance : DefaultTolerance());
  if (a.update) {
    if (old)
      std::cout << "changes against the old baseline:\n"
                << FormatRegress(Regress(*old, current, false), false);
    WriteFileAtomically(a.baseline, BaselineJson(current));
    std::cerr << "seekbench: baseline " << a.baseline << " written from " << rows.size()
              << " rows of code version '" << version << "'\n";
    return 0;
  }
  // The same code version is the same source (core/code_version.h): nothing may change.
  const bool exact = a.exact || old->code_version == version;
  const RegressResult result = Regress(*old, current, exact);
  if (a.json) {
    std::cout << RegressJson(result) << "\n";
  } else {
    std::cout << "seekbench regress: " << a.dir << " (code " << version << ") against "
              << a.baseline << " (code " << old->code_version << ")" << (exact ? ", exact" : "")
              << "\n"
              << FormatRegress(result, exact);
  }
  if (!result.passed) {
    std::cerr << "seekbench: regression against " << a.baseline
              << "; if the change is intended: seekbench regress --baseline " << a.baseline << " "
              << a.dir << " --update\n";
  }
  return result.passed ? 0 : 1;
}

int ExportVerb(const ResultsArgs& a) {
  const ResultStore store = OpenExisting(a.dir);
  const std::vector<ResultRow> rows = store.AllRows();
  const std::string text = a.format == "csv" ? RowsCsv(rows) : RowsJsonl(rows);
  if (a.out.empty()) {
    std::cout << text << std::flush;
  } else {
    WriteFileAtomically(a.out, text);
    std::cerr << "seekbench: " << rows.size() << " rows to " << a.out << "\n";
  }
  return 0;
}

int MergeVerb(const MergeArgs& a) {
  // Everything is checked before the output is touched.
  std::vector<std::string> inputs = a.inputs;
  const std::string suite_yaml = Slurp(inputs.front() + "/suite.resolved.yaml");
  std::set<std::string> versions;
  for (const auto& dir : inputs) {
    if (fs::exists(a.out) && fs::equivalent(dir, a.out)) {
      throw ConfigError("merge: the output folder " + a.out + " is also an input");
    }
    LoadResultsSuite(dir);
    if (Slurp(dir + "/suite.resolved.yaml") != suite_yaml) {
      throw ConfigError("merge: " + dir + " ran another suite (or other settings) than " +
                        inputs.front() + ": their suite.resolved.yaml differ");
    }
    for (const auto& e : OpenExisting(dir).Episodes()) versions.insert(e.code_version);
  }
  if (versions.size() > 1 && !a.allow_mixed_versions) {
    std::string list;
    for (const auto& v : versions) list += (list.empty() ? "" : ", ") + v;
    throw ConfigError("merge: the inputs hold rows of several code versions {" + list +
                      "}; a merged store would mix them. Rerun the shards with one build, or "
                      "pass --allow-mixed-versions (rows stay keyed by code version)");
  }
  // The merged folder is built beside the output (a copy of it, when merging into one), report
  // included, and then put in its place in one step: a merge killed or failing midway leaves
  // the output as it was.
  fs::path target = fs::path(a.out).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();
  const std::string staging = target.string() + ".merging";
  fs::remove_all(staging);  // what a merge killed before left
  if (fs::is_directory(target)) fs::copy(target, staging, fs::copy_options::recursive);
  fs::create_directories(staging);
  fs::copy(inputs.front() + "/suite.resolved.yaml", staging + "/suite.resolved.yaml",
           fs::copy_options::overwrite_existing);
  int episodes = 0, rows_merged = 0;
  {
    ResultStore out = ResultStore::Open(staging + "/results.sqlite");
    for (const auto& dir : inputs) {
      for (const char* sub : {"resolved", "episodes"}) {
        if (fs::is_directory(dir + "/" + sub)) {
          fs::copy(dir + "/" + sub, staging + "/" + sub,
                   fs::copy_options::recursive | fs::copy_options::overwrite_existing);
        }
      }
      const ResultStore in = OpenExisting(dir);
      std::map<std::tuple<std::string, std::string, long long, std::string, std::string>,
               std::vector<ResultRow>>
          by_episode;
      for (auto& r : in.AllRows()) {
        by_episode[{r.suite, r.scenario_hash, r.seed, r.policy, r.code_version}].push_back(r);
      }
      for (const auto& ep : in.Episodes()) {
        const auto& rows =
            by_episode[{ep.suite, ep.scenario_hash, ep.seed, ep.policy, ep.code_version}];
        out.WriteEpisode(ep, rows);
        ++episodes;
        rows_merged += static_cast<int>(rows.size());
      }
    }
  }  // the store is closed (its write-ahead log checkpointed) before the folder moves
  const scenarios::Suite suite = LoadResultsSuite(staging);
  std::string version;
  const std::vector<ResultRow> rows = SuiteRows(staging, suite, "", &version);
  WriteReport(staging, suite, rows);
  ReplaceFolder(staging, target.string());
  std::cerr << "seekbench: merged " << episodes << " episodes (" << rows_merged << " rows) from "
            << inputs.size() << " folders into " << a.out << "/results.sqlite\n";
  PrintSuiteSummary(suite, rows, a.json);
  std::cerr << "seekbench: " << rows.size() << " rows of code version '" << version
            << "'; report in " << a.out << "/report.md\n";
  return 0;
}

}  // namespace seekbench::eval
