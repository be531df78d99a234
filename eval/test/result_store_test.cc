#include "eval/store/result_store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "eval/store/row_io.h"

namespace seekbench::eval {
namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Expects `fn` to throw exactly an `E` whose message contains every string in `parts`.
template <class E>
void ExpectThrowsWith(const std::function<void()>& fn, const std::vector<std::string>& parts) {
  try {
    fn();
    ADD_FAILURE() << "expected an exception";
  } catch (const E& e) {
    for (const std::string& part : parts) {
      EXPECT_TRUE(Contains(e.what(), part)) << "message: " << e.what() << "\nmissing: " << part;
    }
  }
}

EpisodeRecord MakeEpisode(long long seed, const std::string& policy) {
  EpisodeRecord ep;
  ep.suite = "smoke";
  ep.scenario_hash = "cbf29ce484222325";
  ep.seed = seed;
  ep.policy = policy;
  ep.code_version = "v0.1.0-3-gabcdef123456";
  ep.config_yaml = "scenario: two_rooms\nseed: " + std::to_string(seed) + "\n";
  ep.status = "success";
  ep.failure_reason = "";
  ep.wall_time_s = 3.25;
  return ep;
}

ResultRow MakeRow(const EpisodeRecord& ep, int query_index) {
  ResultRow row;
  row.suite = ep.suite;
  row.scenario = "two_rooms";
  row.scenario_hash = ep.scenario_hash;
  row.seed = ep.seed;
  row.policy = ep.policy;
  row.query_index = query_index;
  row.query = query_index % 2 == 0 ? "mug" : "book";
  row.code_version = ep.code_version;
  row.privileges = "ground_truth_container";
  row.status = query_index == 1 ? RowStatus::kFailure : RowStatus::kSuccess;
  row.failure_reason = query_index == 1 ? "not_found" : "";
  row.first_correct = query_index == 0;
  if (query_index != 1) row.time_to_container_s = 12.5 + 0.1 * query_index;
  row.path_length_m = 20.125 + query_index;
  row.containers_visited = 2 + query_index;
  row.sim_time_s = 60.0 / 7.0 + query_index;  // not exactly representable in decimal
  row.wall_time_s = 1.5;
  row.trajectory_hash = "84222325cbf29ce4";
  if (query_index != 1) row.spl = 0.5 + 0.1 * query_index;
  row.collisions = query_index;
  row.localization_error_m = 0.004;
  row.localization_error_max_m = 0.012;
  row.replans = 2 * query_index;
  row.uncarried_objects = query_index;
  row.uncarried_s = 0.25 * query_index;
  if (query_index != 1) row.found_s = 30.0 + query_index;
  if (query_index == 2) row.picked_s = 61.0 / 3.0 + 40.0, row.carried_s = 90.5;
  row.grasp_attempts = query_index;
  row.drops = query_index / 2;
  row.arm_collisions = 3 * query_index;
  row.views_taken = 2 + query_index;
  row.verification_s = 6.5;
  row.decision = query_index % 2 ? "absent" : "found";
  return row;
}

void ExpectRowEq(const ResultRow& a, const ResultRow& b) {
  EXPECT_EQ(a.suite, b.suite);
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.scenario_hash, b.scenario_hash);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.policy, b.policy);
  EXPECT_EQ(a.query_index, b.query_index);
  EXPECT_EQ(a.query, b.query);
  EXPECT_EQ(a.code_version, b.code_version);
  EXPECT_EQ(a.privileges, b.privileges);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.failure_reason, b.failure_reason);
  EXPECT_EQ(a.first_correct, b.first_correct);
  EXPECT_EQ(a.time_to_container_s, b.time_to_container_s);
  EXPECT_EQ(a.path_length_m, b.path_length_m);
  EXPECT_EQ(a.containers_visited, b.containers_visited);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_EQ(a.wall_time_s, b.wall_time_s);
  EXPECT_EQ(a.trajectory_hash, b.trajectory_hash);
  EXPECT_EQ(a.spl, b.spl);
  EXPECT_EQ(a.collisions, b.collisions);
  EXPECT_EQ(a.localization_error_m, b.localization_error_m);
  EXPECT_EQ(a.localization_error_max_m, b.localization_error_max_m);
  EXPECT_EQ(a.replans, b.replans);
  EXPECT_EQ(a.uncarried_objects, b.uncarried_objects);
  EXPECT_EQ(a.uncarried_s, b.uncarried_s);
  EXPECT_EQ(a.found_s, b.found_s);
  EXPECT_EQ(a.picked_s, b.picked_s);
  EXPECT_EQ(a.carried_s, b.carried_s);
  EXPECT_EQ(a.delivered_s, b.delivered_s);
  EXPECT_EQ(a.grasp_attempts, b.grasp_attempts);
  EXPECT_EQ(a.drops, b.drops);
  EXPECT_EQ(a.arm_collisions, b.arm_collisions);
  EXPECT_EQ(a.views_taken, b.views_taken);
  EXPECT_EQ(a.verification_s, b.verification_s);
  EXPECT_EQ(a.decision, b.decision);
}

// Each test gets its own database file, removed before and after.
class ResultStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = ::testing::TempDir() + "seekbench_result_store_" + info->name() + ".db";
    RemoveFiles();
  }
  void TearDown() override { RemoveFiles(); }

  void RemoveFiles() const {
    for (const char* suffix : {"", "-wal", "-shm"}) std::remove((path_ + suffix).c_str());
  }

  // Runs `sql` on the file through a separate connection.
  void ExecRaw(const std::string& sql) const {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
    char* message = nullptr;
    const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message);
    const std::string text = message != nullptr ? message : "";
    sqlite3_free(message);
    sqlite3_close(db);
    ASSERT_EQ(rc, SQLITE_OK) << text;
  }

  std::string path_;
};

TEST_F(ResultStoreTest, RoundTripsThroughReopen) {
  const EpisodeRecord ep = MakeEpisode(7, "tsp");
  const std::vector<ResultRow> rows = {MakeRow(ep, 0), MakeRow(ep, 1), MakeRow(ep, 2)};
  ASSERT_FALSE(rows[1].time_to_container_s.has_value());
  {
    ResultStore store = ResultStore::Open(path_);
    store.WriteEpisode(ep, rows);
  }
  const ResultStore store = ResultStore::Open(path_);
  EXPECT_TRUE(store.HasEpisode(ep.suite, ep.scenario_hash, ep.seed, ep.policy, ep.code_version));
  const std::vector<ResultRow> read = store.Rows("smoke");
  ASSERT_EQ(read.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE("query_index " + std::to_string(i));
    ExpectRowEq(read[i], rows[i]);
  }
  EXPECT_EQ(read[1].time_to_container_s, std::nullopt);
  EXPECT_TRUE(store.Rows("other_suite").empty());
}

TEST(RowIoTest, RowsRoundTripThroughTheWorkersYaml) {
  const EpisodeRecord ep = MakeEpisode(7, "tsp");
  std::vector<ResultRow> rows = {MakeRow(ep, 0), MakeRow(ep, 1), MakeRow(ep, 2)};
  rows[2].delivered_s = 120.0 / 7.0;
  EpisodeTiming timing{12.5, 0.5};
  std::string failure;
  EpisodeTiming read_timing;
  const std::vector<ResultRow> read =
      RowsFromYaml(RowsToYaml(rows, "crash: SIGSEGV", timing), &failure, &read_timing);
  EXPECT_EQ(failure, "crash: SIGSEGV");
  EXPECT_EQ(read_timing.episode_s, 12.5);
  ASSERT_EQ(read.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE("query_index " + std::to_string(i));
    ResultRow expected = rows[i];
    // The worker sends the metric fields; the keys are the parent's.
    expected.suite = expected.scenario = expected.scenario_hash = expected.code_version = "";
    expected.policy = "";
    expected.seed = 0;
    ResultRow got = read[i];
    got.suite = got.scenario = got.scenario_hash = got.code_version = got.policy = "";
    got.seed = 0;
    ExpectRowEq(got, expected);
  }
}

TEST_F(ResultStoreTest, AStoreFromBeforeTheNavigationColumnsIsMigratedAndKeepsItsRows) {
  // The results table as the first schema wrote it, with one row.
  ExecRaw(
      "CREATE TABLE results (suite TEXT NOT NULL, scenario TEXT NOT NULL, scenario_hash TEXT "
      "NOT NULL, seed INTEGER NOT NULL, policy TEXT NOT NULL, query_index INTEGER NOT NULL, "
      "query TEXT NOT NULL, code_version TEXT NOT NULL, privileges TEXT NOT NULL, status TEXT "
      "NOT NULL, failure_reason TEXT NOT NULL, first_correct INTEGER NOT NULL, "
      "time_to_container_s REAL, path_length_m REAL NOT NULL, containers_visited INTEGER NOT "
      "NULL, sim_time_s REAL NOT NULL, wall_time_s REAL NOT NULL, trajectory_hash TEXT NOT "
      "NULL, created_at TEXT NOT NULL DEFAULT 'then', PRIMARY KEY (suite, scenario_hash, seed, "
      "policy, query_index, code_version));"
      "INSERT INTO results VALUES ('smoke', 'two_rooms', 'h', 1, 'tsp', 0, 'mug', 'v0', '', "
      "'success', '', 1, 12.5, 20.0, 2, 30.0, 1.5, 'abc', 'then');");
  ResultStore store = ResultStore::Open(path_);
  std::vector<ResultRow> rows = store.Rows("smoke");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].path_length_m, 20.0);
  EXPECT_FALSE(rows[0].spl.has_value());
  EXPECT_EQ(rows[0].collisions, 0);
  EXPECT_FALSE(rows[0].localization_error_m.has_value());
  EXPECT_EQ(rows[0].replans, 0);
  // New rows go in beside it, with their navigation figures.
  const EpisodeRecord ep = MakeEpisode(2, "tsp");
  store.WriteEpisode(ep, {MakeRow(ep, 0), MakeRow(ep, 2)});
  rows = ResultStore::Open(path_).Rows("smoke");
  ASSERT_EQ(rows.size(), 3u);
  ExpectRowEq(rows[1], MakeRow(ep, 0));
  ExpectRowEq(rows[2], MakeRow(ep, 2));
}

TEST_F(ResultStoreTest, UsesWalAndStoresEpisodeFields) {
  const EpisodeRecord ep = MakeEpisode(3, "oracle");
  ResultStore::Open(path_).WriteEpisode(ep, {MakeRow(ep, 0)});

  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db,
                               "SELECT config_yaml, status, failure_reason, wall_time_s, "
                               "(SELECT created_at FROM results LIMIT 1) FROM episodes",
                               -1, &stmt, nullptr),
            SQLITE_OK);
  ASSERT_EQ(sqlite3_step(stmt), SQLITE_ROW);
  EXPECT_EQ(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0)), ep.config_yaml);
  EXPECT_EQ(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 1)), ep.status);
  EXPECT_EQ(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 2)), ep.failure_reason);
  EXPECT_EQ(sqlite3_column_double(stmt, 3), ep.wall_time_s);
  EXPECT_NE(sqlite3_column_text(stmt, 4), nullptr);
  EXPECT_EQ(sqlite3_step(stmt), SQLITE_DONE);
  sqlite3_finalize(stmt);

  ASSERT_EQ(sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &stmt, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(stmt), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0)), "wal");
  sqlite3_finalize(stmt);
  sqlite3_close(db);
}

TEST_F(ResultStoreTest, WritingAnEpisodeTwiceLeavesOneSetOfRows) {
  ResultStore store = ResultStore::Open(path_);
  const EpisodeRecord ep = MakeEpisode(1, "random");
  const std::vector<ResultRow> rows = {MakeRow(ep, 0), MakeRow(ep, 1)};
  store.WriteEpisode(ep, rows);
  store.WriteEpisode(ep, rows);
  std::vector<ResultRow> read = store.Rows("smoke");
  ASSERT_EQ(read.size(), 2u);
  ExpectRowEq(read[0], rows[0]);
  ExpectRowEq(read[1], rows[1]);

  // A rerun that produced fewer queries replaces the old rows rather than adding to them.
  ResultRow changed = rows[0];
  changed.path_length_m = 99.0;
  store.WriteEpisode(ep, {changed});
  read = store.Rows("smoke");
  ASSERT_EQ(read.size(), 1u);
  ExpectRowEq(read[0], changed);
}

TEST_F(ResultStoreTest, HasEpisodeMatchesTheWholeKey) {
  ResultStore store = ResultStore::Open(path_);
  const EpisodeRecord ep = MakeEpisode(5, "tsp");
  EXPECT_FALSE(store.HasEpisode(ep.suite, ep.scenario_hash, ep.seed, ep.policy, ep.code_version));
  store.WriteEpisode(ep, {});  // An episode with no queries is still an episode.
  EXPECT_TRUE(store.HasEpisode(ep.suite, ep.scenario_hash, ep.seed, ep.policy, ep.code_version));
  EXPECT_FALSE(store.HasEpisode("other", ep.scenario_hash, ep.seed, ep.policy, ep.code_version));
  EXPECT_FALSE(store.HasEpisode(ep.suite, "0000", ep.seed, ep.policy, ep.code_version));
  EXPECT_FALSE(store.HasEpisode(ep.suite, ep.scenario_hash, 6, ep.policy, ep.code_version));
  EXPECT_FALSE(store.HasEpisode(ep.suite, ep.scenario_hash, ep.seed, "random", ep.code_version));
  EXPECT_FALSE(store.HasEpisode(ep.suite, ep.scenario_hash, ep.seed, ep.policy, "v9"));
}

TEST_F(ResultStoreTest, RowsAreOrderedByPolicySeedQueryIndex) {
  ResultStore store = ResultStore::Open(path_);
  for (const std::string policy : {"tsp", "oracle"}) {
    for (const long long seed : {2LL, 10LL, 1LL}) {
      const EpisodeRecord ep = MakeEpisode(seed, policy);
      store.WriteEpisode(ep, {MakeRow(ep, 2), MakeRow(ep, 0), MakeRow(ep, 1)});
    }
  }
  const std::vector<ResultRow> read = store.Rows("smoke");
  ASSERT_EQ(read.size(), 18u);
  std::vector<std::tuple<std::string, long long, int>> keys;
  for (const ResultRow& row : read) keys.emplace_back(row.policy, row.seed, row.query_index);
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
  EXPECT_EQ(std::get<0>(keys.front()), "oracle");
  EXPECT_EQ(std::get<1>(keys.back()), 10);
}

TEST_F(ResultStoreTest, ThrowsOnUnwritablePath) {
  const std::string bad = ::testing::TempDir() + "seekbench_no_such_dir/sub/results.db";
  ExpectThrowsWith<std::runtime_error>([&] { ResultStore::Open(bad); },
                                       {bad, "unable to open database file"});
}

TEST_F(ResultStoreTest, ThrowsOnAFileThatIsNotADatabase) {
  std::FILE* file = std::fopen(path_.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  const std::string junk(4096, 'x');
  std::fwrite(junk.data(), 1, junk.size(), file);
  std::fclose(file);
  ExpectThrowsWith<std::runtime_error>([&] { ResultStore::Open(path_); },
                                       {path_, "not a database"});
}

TEST_F(ResultStoreTest, SqliteErrorRollsBackTheWholeEpisode) {
  ResultStore store = ResultStore::Open(path_);
  ExecRaw(
      "CREATE TRIGGER fail_second BEFORE INSERT ON results WHEN NEW.query_index = 1 "
      "BEGIN SELECT RAISE(ABORT, 'injected failure'); END;");
  const EpisodeRecord ep = MakeEpisode(4, "tsp");
  ExpectThrowsWith<std::runtime_error>(
      [&] {
        store.WriteEpisode(ep, {MakeRow(ep, 0), MakeRow(ep, 1)});
      },
      {path_, "injected failure"});
  EXPECT_FALSE(store.HasEpisode(ep.suite, ep.scenario_hash, ep.seed, ep.policy, ep.code_version));
  EXPECT_TRUE(store.Rows("smoke").empty());

  // The connection is usable again once the cause is gone.
  ExecRaw("DROP TRIGGER fail_second");
  store.WriteEpisode(ep, {MakeRow(ep, 0), MakeRow(ep, 1)});
  EXPECT_EQ(store.Rows("smoke").size(), 2u);
}

TEST_F(ResultStoreTest, RejectsRowsOfAnotherEpisode) {
  ResultStore store = ResultStore::Open(path_);
  const EpisodeRecord ep = MakeEpisode(4, "tsp");
  ResultRow stray = MakeRow(ep, 1);
  stray.seed = 5;
  ExpectThrowsWith<std::invalid_argument>(
      [&] {
        store.WriteEpisode(ep, {MakeRow(ep, 0), stray});
      },
      {"not the episode's key"});
  ExpectThrowsWith<std::invalid_argument>(
      [&] {
        store.WriteEpisode(ep, {MakeRow(ep, 0), MakeRow(ep, 0)});
      },
      {"appears twice"});
  EXPECT_FALSE(store.HasEpisode(ep.suite, ep.scenario_hash, ep.seed, ep.policy, ep.code_version));
}

TEST_F(ResultStoreTest, MovesKeepTheConnection) {
  ResultStore first = ResultStore::Open(path_);
  const EpisodeRecord ep = MakeEpisode(8, "oracle");
  ResultStore second = std::move(first);
  second.WriteEpisode(ep, {MakeRow(ep, 0)});
  ResultStore third = ResultStore::Open(path_ + ".other");
  third = std::move(second);
  EXPECT_EQ(third.path(), path_);
  EXPECT_EQ(third.Rows("smoke").size(), 1u);
  for (const char* suffix : {"", "-wal", "-shm"}) std::remove((path_ + ".other" + suffix).c_str());
}

}  // namespace
}  // namespace seekbench::eval
