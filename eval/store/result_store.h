#pragma once
/// Durable store of scored episodes: one SQLite file per suite run, safe to resume and to share
/// between worker processes (WAL mode, 10 s busy timeout).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "eval/store/result.h"

struct sqlite3;  // Keeps <sqlite3.h> out of the public header.

namespace seekbench::eval {

/// One episode (one scenario, seed and policy, all its queries) as the suite runner ran it.
/// Key: (suite, scenario_hash, seed, policy, code_version).
struct EpisodeRecord {
  std::string suite;
  std::string scenario_hash;  // hex FNV-1a of the resolved scenario YAML
  long long seed{0};
  std::string policy;
  std::string code_version;
  std::string config_yaml;     // the resolved configuration the episode ran with
  std::string status;          // "completed" | "failed" (the episode's process, not a query)
  std::string failure_reason;  // "" when the episode ran to its end
  double wall_time_s{0.0};     // wall-clock time of the whole episode
  std::string variant;         // the suite variant (scenarios::SuiteVariant::id)
};

/// A SQLite database with two tables: `episodes` (one row per EpisodeRecord) and `results`
/// (one row per ResultRow, plus a `created_at` UTC timestamp set by the database).
///
/// Movable, not copyable; the connection closes when the object is destroyed. One object must
/// not be used from two threads at once; separate processes may each open the same file.
class ResultStore {
 public:
  /// Opens the database at `path`, creating the file and the schema if they are missing, and
  /// sets `journal_mode=WAL`, `synchronous=NORMAL` and a 10 s busy timeout.
  /// @throws std::runtime_error naming `path` and SQLite's message if the file cannot be opened
  ///   or created (e.g. its directory does not exist), is not a database, or refuses WAL mode.
  static ResultStore Open(const std::string& path);

  ResultStore(ResultStore&& other) noexcept;
  ResultStore& operator=(ResultStore&& other) noexcept;
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;
  ~ResultStore();

  /// Writes `episode` and all of its query rows in one transaction (BEGIN IMMEDIATE ... COMMIT),
  /// replacing an earlier write of the same episode key: query rows stored under that key before
  /// are deleted, so the episode afterwards holds exactly `rows`.
  /// @throws std::invalid_argument if a row's (suite, scenario_hash, seed, policy, code_version)
  ///   differs from `episode`'s, or two rows share a query_index; nothing is written.
  /// @throws std::runtime_error naming the database path and SQLite's message on any SQLite
  ///   error; the transaction is rolled back, so the store is as it was before the call.
  void WriteEpisode(const EpisodeRecord& episode, const std::vector<ResultRow>& rows);

  /// The stored status of the episode with this key ("completed" | "failed"), nullopt if it
  /// has not been written.
  /// @throws std::runtime_error on a SQLite error.
  std::optional<std::string> EpisodeStatus(const std::string& suite,
                                           const std::string& scenario_hash, long long seed,
                                           const std::string& policy,
                                           const std::string& code_version) const;

  /// True if an episode with this key has been written.
  /// @throws std::runtime_error on a SQLite error.
  bool HasEpisode(const std::string& suite, const std::string& scenario_hash, long long seed,
                  const std::string& policy, const std::string& code_version) const;

  /// All query rows of `suite` (every scenario and code version), ordered by policy, seed and
  /// query_index (then scenario_hash and code_version, so the order is total).
  /// @throws std::runtime_error on a SQLite error.
  std::vector<ResultRow> Rows(const std::string& suite) const;
  /// Every query row of every suite, ordered by suite, variant, policy, seed, query_index.
  std::vector<ResultRow> AllRows() const;
  /// Episodes of `suite` stored per code version.
  std::map<std::string, int> EpisodesPerCodeVersion(const std::string& suite) const;
  /// The code version of the suite's most recently written row ("" if none).
  std::string LatestCodeVersion(const std::string& suite) const;
  /// Every episode record, ordered by suite, variant, policy, seed.
  std::vector<EpisodeRecord> Episodes() const;

  /// Caps the database at `pages` pages (SQLite's max_page_count; never below its current
  /// size): a write that needs more fails with SQLITE_FULL, as on a full disk.
  void SetMaxPageCount(long long pages);

  /// The path the store was opened with.
  const std::string& path() const { return path_; }

 private:
  ResultStore(std::string path, sqlite3* db);
  std::vector<ResultRow> SelectRows(const std::string& where, const std::string& suite) const;

  std::string path_;
  sqlite3* db_{nullptr};  // Owned; null only in a moved-from object.
};

}  // namespace seekbench::eval
