#include "eval/store/result_store.h"

#include <sqlite3.h>

#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

namespace seekbench::eval {
namespace {

constexpr int kBusyTimeoutMs = 10'000;

constexpr const char* kSchemaSql = R"sql(
CREATE TABLE IF NOT EXISTS episodes (
  suite TEXT NOT NULL,
  scenario_hash TEXT NOT NULL,
  seed INTEGER NOT NULL,
  policy TEXT NOT NULL,
  code_version TEXT NOT NULL,
  config_yaml TEXT NOT NULL,
  status TEXT NOT NULL,
  failure_reason TEXT NOT NULL,
  wall_time_s REAL NOT NULL,
  variant TEXT NOT NULL DEFAULT '',
  PRIMARY KEY (suite, scenario_hash, seed, policy, code_version)
);
CREATE TABLE IF NOT EXISTS results (
  suite TEXT NOT NULL,
  scenario TEXT NOT NULL,
  scenario_hash TEXT NOT NULL,
  seed INTEGER NOT NULL,
  policy TEXT NOT NULL,
  query_index INTEGER NOT NULL,
  query TEXT NOT NULL,
  code_version TEXT NOT NULL,
  privileges TEXT NOT NULL,
  status TEXT NOT NULL,
  failure_reason TEXT NOT NULL,
  first_correct INTEGER NOT NULL CHECK (first_correct IN (0, 1)),
  time_to_container_s REAL,
  path_length_m REAL NOT NULL,
  containers_visited INTEGER NOT NULL,
  sim_time_s REAL NOT NULL,
  wall_time_s REAL NOT NULL,
  trajectory_hash TEXT NOT NULL,
  spl REAL,
  collisions INTEGER NOT NULL DEFAULT 0,
  localization_error_m REAL,
  localization_error_max_m REAL,
  replans INTEGER NOT NULL DEFAULT 0,
  request TEXT NOT NULL DEFAULT '',
  target_table INTEGER NOT NULL DEFAULT -1,
  semantic_scores TEXT NOT NULL DEFAULT '',
  fallback TEXT NOT NULL DEFAULT '',
  variant TEXT NOT NULL DEFAULT '',
  params TEXT NOT NULL DEFAULT '',
  reported_object TEXT NOT NULL DEFAULT '',
  reported_distance_m REAL,
  target_offset_m REAL,
  uncarried_objects INTEGER NOT NULL DEFAULT 0,
  uncarried_s REAL NOT NULL DEFAULT 0,
  found_s REAL,
  picked_s REAL,
  carried_s REAL,
  delivered_s REAL,
  grasp_attempts INTEGER NOT NULL DEFAULT 0,
  drops INTEGER NOT NULL DEFAULT 0,
  arm_collisions INTEGER NOT NULL DEFAULT 0,
  views_taken INTEGER NOT NULL DEFAULT 0,
  verification_s REAL NOT NULL DEFAULT 0,
  decision TEXT NOT NULL DEFAULT '',
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  PRIMARY KEY (suite, scenario_hash, seed, policy, query_index, code_version)
);
)sql";

constexpr const char* kInsertEpisodeSql =
    "INSERT OR REPLACE INTO episodes (suite, scenario_hash, seed, policy, code_version, "
    "config_yaml, status, failure_reason, wall_time_s, variant) "
    "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)";

constexpr const char* kDeleteEpisodeRowsSql =
    "DELETE FROM results "
    "WHERE suite = ?1 AND scenario_hash = ?2 AND seed = ?3 AND policy = ?4 AND code_version = ?5";

constexpr const char* kInsertRowSql =
    "INSERT OR REPLACE INTO results (suite, scenario, scenario_hash, seed, policy, query_index, "
    "query, code_version, privileges, status, failure_reason, first_correct, "
    "time_to_container_s, path_length_m, containers_visited, sim_time_s, wall_time_s, "
    "trajectory_hash, spl, collisions, localization_error_m, localization_error_max_m, replans, "
    "request, target_table, semantic_scores, fallback, variant, params, reported_object, "
    "reported_distance_m, target_offset_m, uncarried_objects, uncarried_s, found_s, picked_s, "
    "carried_s, delivered_s, grasp_attempts, drops, arm_collisions, views_taken, verification_s, "
    "decision) "
    "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, "
    "?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26, ?27, ?28, ?29, ?30, ?31, ?32, ?33, ?34, ?35, ?36, "
    "?37, ?38, ?39, ?40, ?41, ?42, ?43, ?44)";

// Columns added after the first schema, with their definitions: a store written by an older
// seekbench gains them on open (older rows read NULL or 0).
constexpr std::pair<const char*, const char*> kAddedColumns[] = {
    {"spl", "REAL"},
    {"collisions", "INTEGER NOT NULL DEFAULT 0"},
    {"localization_error_m", "REAL"},
    {"localization_error_max_m", "REAL"},
    {"replans", "INTEGER NOT NULL DEFAULT 0"},
    {"request", "TEXT NOT NULL DEFAULT ''"},
    {"target_table", "INTEGER NOT NULL DEFAULT -1"},
    {"semantic_scores", "TEXT NOT NULL DEFAULT ''"},
    {"fallback", "TEXT NOT NULL DEFAULT ''"},
    {"variant", "TEXT NOT NULL DEFAULT ''"},
    {"params", "TEXT NOT NULL DEFAULT ''"},
    {"reported_object", "TEXT NOT NULL DEFAULT ''"},
    {"reported_distance_m", "REAL"},
    {"target_offset_m", "REAL"},
    {"uncarried_objects", "INTEGER NOT NULL DEFAULT 0"},
    {"uncarried_s", "REAL NOT NULL DEFAULT 0"},
    {"found_s", "REAL"},
    {"picked_s", "REAL"},
    {"carried_s", "REAL"},
    {"delivered_s", "REAL"},
    {"grasp_attempts", "INTEGER NOT NULL DEFAULT 0"},
    {"drops", "INTEGER NOT NULL DEFAULT 0"},
    {"arm_collisions", "INTEGER NOT NULL DEFAULT 0"},
    {"views_taken", "INTEGER NOT NULL DEFAULT 0"},
    {"verification_s", "REAL NOT NULL DEFAULT 0"},
    {"decision", "TEXT NOT NULL DEFAULT ''"},
};
constexpr std::pair<const char*, const char*> kAddedEpisodeColumns[] = {
    {"variant", "TEXT NOT NULL DEFAULT ''"},
};

constexpr const char* kEpisodeStatusSql =
    "SELECT status FROM episodes "
    "WHERE suite = ?1 AND scenario_hash = ?2 AND seed = ?3 AND policy = ?4 AND code_version = ?5 "
    "LIMIT 1";

// Same column order as kInsertRowSql.
constexpr const char* kSelectRowsSql =
    "SELECT suite, scenario, scenario_hash, seed, policy, query_index, query, code_version, "
    "privileges, status, failure_reason, first_correct, time_to_container_s, path_length_m, "
    "containers_visited, sim_time_s, wall_time_s, trajectory_hash, spl, collisions, "
    "localization_error_m, localization_error_max_m, replans, request, target_table, "
    "semantic_scores, fallback, variant, params, reported_object, reported_distance_m, "
    "target_offset_m, uncarried_objects, uncarried_s, found_s, picked_s, carried_s, "
    "delivered_s, grasp_attempts, drops, arm_collisions, views_taken, verification_s, decision "
    "FROM results ";
constexpr const char* kRowsOrderSql =
    " ORDER BY suite, variant, policy, seed, query_index, scenario_hash, code_version";

constexpr const char* kSelectEpisodesSql =
    "SELECT suite, scenario_hash, seed, policy, code_version, config_yaml, status, "
    "failure_reason, wall_time_s, variant FROM episodes "
    "ORDER BY suite, variant, policy, seed, scenario_hash, code_version";

[[noreturn]] void ThrowSqlite(const std::string& path, const std::string& what,
                              const std::string& sqlite_message) {
  throw std::runtime_error("ResultStore '" + path + "': " + what + ": " + sqlite_message);
}

[[noreturn]] void ThrowSqlite(sqlite3* db, const std::string& path, const std::string& what) {
  ThrowSqlite(path, what, sqlite3_errmsg(db));
}

void Exec(sqlite3* db, const std::string& path, const char* sql, const std::string& what) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message != nullptr ? message : sqlite3_errmsg(db);
    sqlite3_free(message);
    ThrowSqlite(path, what, text);
  }
}

// A prepared statement, finalized on destruction. Every failure throws naming the db path.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& path, const char* sql) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db_, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      ThrowSqlite(db_, path_, std::string("preparing \"") + sql + "\"");
    }
  }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement() { sqlite3_finalize(stmt_); }

  void Bind(int index, const std::string& value) {
    Check(sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()),
                            SQLITE_TRANSIENT),
          "binding");
  }
  void Bind(int index, long long value) {
    Check(sqlite3_bind_int64(stmt_, index, value), "binding");
  }
  void Bind(int index, int value) { Check(sqlite3_bind_int(stmt_, index, value), "binding"); }
  void Bind(int index, bool value) { Bind(index, value ? 1 : 0); }
  void Bind(int index, double value) { Check(sqlite3_bind_double(stmt_, index, value), "binding"); }
  void Bind(int index, const std::optional<double>& value) {
    if (value.has_value()) {
      Bind(index, *value);
    } else {
      Check(sqlite3_bind_null(stmt_, index), "binding");
    }
  }

  // Binds the five episode-key columns to ?1..?5.
  void BindEpisodeKey(const std::string& suite, const std::string& scenario_hash, long long seed,
                      const std::string& policy, const std::string& code_version) {
    Bind(1, suite);
    Bind(2, scenario_hash);
    Bind(3, seed);
    Bind(4, policy);
    Bind(5, code_version);
  }

  // Returns true if a row is available, false when the statement is done.
  bool Step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    ThrowSqlite(db_, path_, std::string("executing \"") + sqlite3_sql(stmt_) + "\"");
  }

  // Runs a statement that returns no rows.
  void Run() {
    if (Step()) {
      ThrowSqlite(path_, std::string("executing \"") + sqlite3_sql(stmt_) + "\"",
                  "unexpected result row");
    }
  }

  // Makes the statement ready to be bound and run again.
  void Reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }

  std::string Text(int column) const {
    const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
    if (text == nullptr) return std::string();
    return std::string(text, static_cast<size_t>(sqlite3_column_bytes(stmt_, column)));
  }
  long long Int64(int column) const { return sqlite3_column_int64(stmt_, column); }
  int Int(int column) const { return sqlite3_column_int(stmt_, column); }
  double Double(int column) const { return sqlite3_column_double(stmt_, column); }
  std::optional<double> OptionalDouble(int column) const {
    if (sqlite3_column_type(stmt_, column) == SQLITE_NULL) return std::nullopt;
    return Double(column);
  }

 private:
  void Check(int rc, const char* what) {
    if (rc != SQLITE_OK) {
      ThrowSqlite(db_, path_, std::string(what) + " a parameter of \"" + sqlite3_sql(stmt_) + "\"");
    }
  }

  sqlite3* db_;
  const std::string& path_;
  sqlite3_stmt* stmt_{nullptr};
};

// BEGIN IMMEDIATE on construction; ROLLBACK on destruction unless Commit() succeeded.
class Transaction {
 public:
  Transaction(sqlite3* db, const std::string& path) : db_(db), path_(path) {
    Exec(db_, path_, "BEGIN IMMEDIATE", "beginning a transaction");
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction() {
    // SQLite may already have rolled back on its own (e.g. after SQLITE_FULL).
    if (!committed_ && sqlite3_get_autocommit(db_) == 0) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    }
  }

  void Commit() {
    Exec(db_, path_, "COMMIT", "committing a transaction");
    committed_ = true;
  }

 private:
  sqlite3* db_;
  const std::string& path_;
  bool committed_{false};
};

std::string DescribeEpisode(const EpisodeRecord& ep) {
  return "(suite '" + ep.suite + "', scenario_hash '" + ep.scenario_hash + "', seed " +
         std::to_string(ep.seed) + ", policy '" + ep.policy + "', code_version '" +
         ep.code_version + "')";
}

void CheckRowsBelongTo(const EpisodeRecord& ep, const std::vector<ResultRow>& rows) {
  std::set<int> query_indices;
  for (const ResultRow& row : rows) {
    if (row.suite != ep.suite || row.scenario_hash != ep.scenario_hash || row.seed != ep.seed ||
        row.policy != ep.policy || row.code_version != ep.code_version) {
      throw std::invalid_argument(
          "ResultStore::WriteEpisode: row with query_index " + std::to_string(row.query_index) +
          " has key (suite '" + row.suite + "', scenario_hash '" + row.scenario_hash + "', seed " +
          std::to_string(row.seed) + ", policy '" + row.policy + "', code_version '" +
          row.code_version + "'), which is not the episode's key " + DescribeEpisode(ep));
    }
    if (!query_indices.insert(row.query_index).second) {
      throw std::invalid_argument("ResultStore::WriteEpisode: query_index " +
                                  std::to_string(row.query_index) + " appears twice in episode " +
                                  DescribeEpisode(ep));
    }
  }
}

// Adds the columns of `added` that `table` lacks (a store written by an older seekbench).
template <std::size_t N>
void AddMissingColumns(sqlite3* db, const std::string& path, const char* table,
                       const std::pair<const char*, const char*> (&added)[N]) {
  std::set<std::string> have;
  {
    Statement info(db, path, (std::string("PRAGMA table_info(") + table + ")").c_str());
    while (info.Step()) have.insert(info.Text(1));
  }
  for (const auto& [name, definition] : added) {
    if (have.count(name)) continue;
    const std::string sql =
        std::string("ALTER TABLE ") + table + " ADD COLUMN " + name + " " + definition;
    Exec(db, path, sql.c_str(), std::string("adding column ") + name);
  }
}

}  // namespace

ResultStore ResultStore::Open(const std::string& path) {
  sqlite3* db = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close_v2(db);
    ThrowSqlite(path, "opening the database", message);
  }
  ResultStore store(path, db);  // Owns db from here on, also if a step below throws.

  if (sqlite3_busy_timeout(db, kBusyTimeoutMs) != SQLITE_OK) {
    ThrowSqlite(db, path, "setting the busy timeout");
  }
  if (sqlite3_exec(db, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) !=
          SQLITE_OK &&
      (sqlite3_errcode(db) == SQLITE_NOTADB || sqlite3_errcode(db) == SQLITE_CORRUPT)) {
    throw std::runtime_error(path +
                             ": not a results store (not an SQLite database, or "
                             "damaged: " +
                             std::string(sqlite3_errmsg(db)) +
                             "); it is left as it is: restore it from a copy, or move it away "
                             "to start a new store");
  }
  {
    Statement journal(db, store.path_, "PRAGMA journal_mode=WAL");
    std::string mode;
    if (journal.Step()) mode = journal.Text(0);
    if (mode != "wal") {
      ThrowSqlite(path, "setting journal_mode=WAL",
                  "the database reports journal_mode '" + mode + "'");
    }
  }
  Exec(db, path, "PRAGMA synchronous=NORMAL", "setting synchronous=NORMAL");

  Transaction transaction(db, store.path_);
  Exec(db, path, kSchemaSql, "creating the schema");
  AddMissingColumns(db, store.path_, "results", kAddedColumns);
  AddMissingColumns(db, store.path_, "episodes", kAddedEpisodeColumns);
  transaction.Commit();
  return store;
}

ResultStore::ResultStore(std::string path, sqlite3* db) : path_(std::move(path)), db_(db) {}

ResultStore::ResultStore(ResultStore&& other) noexcept
    : path_(std::move(other.path_)), db_(std::exchange(other.db_, nullptr)) {}

ResultStore& ResultStore::operator=(ResultStore&& other) noexcept {
  if (this != &other) {
    sqlite3_close_v2(db_);
    path_ = std::move(other.path_);
    db_ = std::exchange(other.db_, nullptr);
  }
  return *this;
}

ResultStore::~ResultStore() { sqlite3_close_v2(db_); }

void ResultStore::WriteEpisode(const EpisodeRecord& episode, const std::vector<ResultRow>& rows) {
  SEEKBENCH_DEMAND(db_ != nullptr, "ResultStore::WriteEpisode on a moved-from store");
  CheckRowsBelongTo(episode, rows);

  Transaction transaction(db_, path_);
  {
    Statement insert_episode(db_, path_, kInsertEpisodeSql);
    insert_episode.BindEpisodeKey(episode.suite, episode.scenario_hash, episode.seed,
                                  episode.policy, episode.code_version);
    insert_episode.Bind(6, episode.config_yaml);
    insert_episode.Bind(7, episode.status);
    insert_episode.Bind(8, episode.failure_reason);
    insert_episode.Bind(9, episode.wall_time_s);
    insert_episode.Bind(10, episode.variant);
    insert_episode.Run();

    Statement delete_rows(db_, path_, kDeleteEpisodeRowsSql);
    delete_rows.BindEpisodeKey(episode.suite, episode.scenario_hash, episode.seed, episode.policy,
                               episode.code_version);
    delete_rows.Run();

    Statement insert_row(db_, path_, kInsertRowSql);
    for (const ResultRow& row : rows) {
      insert_row.Reset();
      insert_row.Bind(1, row.suite);
      insert_row.Bind(2, row.scenario);
      insert_row.Bind(3, row.scenario_hash);
      insert_row.Bind(4, row.seed);
      insert_row.Bind(5, row.policy);
      insert_row.Bind(6, row.query_index);
      insert_row.Bind(7, row.query);
      insert_row.Bind(8, row.code_version);
      insert_row.Bind(9, row.privileges);
      insert_row.Bind(10, std::string(RowStatusName(row.status)));
      insert_row.Bind(11, row.failure_reason);
      insert_row.Bind(12, row.first_correct);
      insert_row.Bind(13, row.time_to_container_s);
      insert_row.Bind(14, row.path_length_m);
      insert_row.Bind(15, row.containers_visited);
      insert_row.Bind(16, row.sim_time_s);
      insert_row.Bind(17, row.wall_time_s);
      insert_row.Bind(18, row.trajectory_hash);
      insert_row.Bind(19, row.spl);
      insert_row.Bind(20, row.collisions);
      insert_row.Bind(21, row.localization_error_m);
      insert_row.Bind(22, row.localization_error_max_m);
      insert_row.Bind(23, row.replans);
      insert_row.Bind(24, row.request);
      insert_row.Bind(25, row.target_table);
      insert_row.Bind(26, row.semantic_scores);
      insert_row.Bind(27, row.fallback);
      insert_row.Bind(28, row.variant);
      insert_row.Bind(29, row.params);
      insert_row.Bind(30, row.reported_object);
      insert_row.Bind(31, row.reported_distance_m);
      insert_row.Bind(32, row.target_offset_m);
      insert_row.Bind(33, row.uncarried_objects);
      insert_row.Bind(34, row.uncarried_s);
      insert_row.Bind(35, row.found_s);
      insert_row.Bind(36, row.picked_s);
      insert_row.Bind(37, row.carried_s);
      insert_row.Bind(38, row.delivered_s);
      insert_row.Bind(39, row.grasp_attempts);
      insert_row.Bind(40, row.drops);
      insert_row.Bind(41, row.arm_collisions);
      insert_row.Bind(42, row.views_taken);
      insert_row.Bind(43, row.verification_s);
      insert_row.Bind(44, row.decision);
      insert_row.Run();
    }
  }  // Statements are finalized before COMMIT.
  transaction.Commit();
}

std::optional<std::string> ResultStore::EpisodeStatus(const std::string& suite,
                                                      const std::string& scenario_hash,
                                                      long long seed, const std::string& policy,
                                                      const std::string& code_version) const {
  SEEKBENCH_DEMAND(db_ != nullptr, "ResultStore::EpisodeStatus on a moved-from store");
  Statement query(db_, path_, kEpisodeStatusSql);
  query.BindEpisodeKey(suite, scenario_hash, seed, policy, code_version);
  if (!query.Step()) return std::nullopt;
  return query.Text(0);
}

bool ResultStore::HasEpisode(const std::string& suite, const std::string& scenario_hash,
                             long long seed, const std::string& policy,
                             const std::string& code_version) const {
  return EpisodeStatus(suite, scenario_hash, seed, policy, code_version).has_value();
}

std::vector<ResultRow> ResultStore::Rows(const std::string& suite) const {
  return SelectRows("WHERE suite = ?1", suite);
}

std::vector<ResultRow> ResultStore::AllRows() const { return SelectRows("", ""); }

std::vector<ResultRow> ResultStore::SelectRows(const std::string& where,
                                               const std::string& suite) const {
  SEEKBENCH_DEMAND(db_ != nullptr, "ResultStore::Rows on a moved-from store");
  const std::string sql = kSelectRowsSql + where + kRowsOrderSql;
  Statement query(db_, path_, sql.c_str());
  if (!where.empty()) query.Bind(1, suite);
  std::vector<ResultRow> rows;
  while (query.Step()) {
    ResultRow row;
    row.suite = query.Text(0);
    row.scenario = query.Text(1);
    row.scenario_hash = query.Text(2);
    row.seed = query.Int64(3);
    row.policy = query.Text(4);
    row.query_index = query.Int(5);
    row.query = query.Text(6);
    row.code_version = query.Text(7);
    row.privileges = query.Text(8);
    row.status = ParseRowStatus(query.Text(9));
    row.failure_reason = query.Text(10);
    row.first_correct = query.Int(11) != 0;
    row.time_to_container_s = query.OptionalDouble(12);
    row.path_length_m = query.Double(13);
    row.containers_visited = query.Int(14);
    row.sim_time_s = query.Double(15);
    row.wall_time_s = query.Double(16);
    row.trajectory_hash = query.Text(17);
    row.spl = query.OptionalDouble(18);
    row.collisions = query.Int(19);
    row.localization_error_m = query.OptionalDouble(20);
    row.localization_error_max_m = query.OptionalDouble(21);
    row.replans = query.Int(22);
    row.request = query.Text(23);
    row.target_table = query.Int(24);
    row.semantic_scores = query.Text(25);
    row.fallback = query.Text(26);
    row.variant = query.Text(27);
    if (row.variant.empty()) row.variant = row.scenario;  // a store from before suites
    row.params = query.Text(28);
    row.reported_object = query.Text(29);
    row.reported_distance_m = query.OptionalDouble(30);
    row.target_offset_m = query.OptionalDouble(31);
    row.uncarried_objects = query.Int(32);
    row.uncarried_s = query.Double(33);
    row.found_s = query.OptionalDouble(34);
    row.picked_s = query.OptionalDouble(35);
    row.carried_s = query.OptionalDouble(36);
    row.delivered_s = query.OptionalDouble(37);
    row.grasp_attempts = query.Int(38);
    row.drops = query.Int(39);
    row.arm_collisions = query.Int(40);
    row.views_taken = query.Int(41);
    row.verification_s = query.Double(42);
    row.decision = query.Text(43);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::map<std::string, int> ResultStore::EpisodesPerCodeVersion(const std::string& suite) const {
  SEEKBENCH_DEMAND(db_ != nullptr, "ResultStore::EpisodesPerCodeVersion on a moved-from store");
  Statement query(db_, path_,
                  "SELECT code_version, COUNT(*) FROM episodes WHERE suite = ?1 "
                  "GROUP BY code_version");
  query.Bind(1, suite);
  std::map<std::string, int> counts;
  while (query.Step()) counts[query.Text(0)] = query.Int(1);
  return counts;
}

std::string ResultStore::LatestCodeVersion(const std::string& suite) const {
  SEEKBENCH_DEMAND(db_ != nullptr, "ResultStore::LatestCodeVersion on a moved-from store");
  Statement query(db_, path_,
                  "SELECT code_version FROM results WHERE suite = ?1 "
                  "ORDER BY created_at DESC, rowid DESC LIMIT 1");
  query.Bind(1, suite);
  return query.Step() ? query.Text(0) : std::string();
}

std::vector<EpisodeRecord> ResultStore::Episodes() const {
  SEEKBENCH_DEMAND(db_ != nullptr, "ResultStore::Episodes on a moved-from store");
  Statement query(db_, path_, kSelectEpisodesSql);
  std::vector<EpisodeRecord> episodes;
  while (query.Step()) {
    EpisodeRecord ep;
    ep.suite = query.Text(0);
    ep.scenario_hash = query.Text(1);
    ep.seed = query.Int64(2);
    ep.policy = query.Text(3);
    ep.code_version = query.Text(4);
    ep.config_yaml = query.Text(5);
    ep.status = query.Text(6);
    ep.failure_reason = query.Text(7);
    ep.wall_time_s = query.Double(8);
    ep.variant = query.Text(9);
    episodes.push_back(std::move(ep));
  }
  return episodes;
}

void ResultStore::SetMaxPageCount(long long pages) {
  SEEKBENCH_DEMAND(db_ != nullptr, "ResultStore::SetMaxPageCount on a moved-from store");
  const std::string sql = "PRAGMA max_page_count=" + std::to_string(pages);
  Statement pragma(db_, path_, sql.c_str());
  while (pragma.Step()) {
  }
}

}  // namespace seekbench::eval
