#pragma once
/// Runs a suite's episodes (variants x policies x seeds), each in its own process, N at a time,
/// and keeps every finished episode in the result store (one transaction each), so a killed
/// run resumes where it stopped. A crash, signal, wall-clock timeout or memory overrun becomes
/// that episode's recorded failure; the suite goes on.

#include <string>
#include <vector>

#include "eval/store/result.h"
#include "scenarios/suite.h"

namespace seekbench::eval {

/// A deterministic slice of a suite's episodes: those whose index in the suite's episode order
/// is `index` modulo `count`.
struct Shard {
  int index{0};
  int count{1};
};

/// Parses "i/N" with 0 <= i < N. @throws std::invalid_argument naming `text`.
Shard ParseShard(const std::string& text);

struct SuiteOptions {
  std::string out_dir;       // default: out/<suite name>
  std::string models_path;   // the recognizer (seekbench train recognizer): folder or file
  int workers{0};            // episodes at once; 0: the number of cores
  bool pictures{true};       // a top-down trajectory picture per episode
  bool rerun_failed{false};  // run again the stored episodes that failed (crash, timeout, ...)
  Shard shard;
  long long store_max_pages{0};  // > 0: cap the store (simulates a full disk in tests)
  double replay_hz{10.0};        // episodes/<id>.replay frames per sim second; 0: none
  bool replay_sensors{false};    // the replay logs also hold every RGB-D frame and laser scan
  /// The episodes of a seed share its passive phase: it runs once, and a copy of that process
  /// per policy runs the queries (eval/run/episode_group.h); the same rows either way.
  bool share_passive{true};
  /// Tests: a thread is left running where a seed's process would fork (kRunApart's path).
  bool thread_at_fork{false};
};

/// Where a suite run's time went (wall clock, seconds), to measure the harness itself.
struct SuiteTiming {
  double wall_s{0.0};  // the whole run, store open to the last write
  int workers{1};
  double child_wall_s{0.0};  // sum over episodes: fork to reap
  double episode_s{0.0};     // sum over episodes: RunEpisode + Score inside the child
  double outputs_s{0.0};     // sum over episodes: the child writing the episode's files
  double store_s{0.0};       // sum over episodes: the store transaction
  /// (child_wall - episode + store) / (workers x wall): process start and exit, handing the
  /// rows over, the episode's files, the store and the progress line, against all worker time.
  double OverheadFraction() const;
};

struct SuiteOutcome {
  std::string out_dir;
  std::vector<ResultRow> rows;  // this run's rows (the suite's variants, seeds and policies)
  int episodes_run{0};
  int episodes_skipped{0};  // already in the store
  int episodes_failed{0};   // of those run: crashed, killed, timed out, errors
  SuiteTiming timing;
};

/// The number of cores this process may use.
int DefaultWorkers();

/// @throws ConfigError / std::runtime_error for bad input (missing models) before any output
/// is written; std::runtime_error when the store cannot take a finished episode (a full disk),
/// after stopping the other episodes (the store keeps what was written before).
SuiteOutcome RunSuite(const scenarios::Suite& suite, const SuiteOptions& options);

}  // namespace seekbench::eval
