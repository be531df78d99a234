#pragma once
/// The episodes of one seed under several policies, run from one child of the suite runner.
/// Nothing before an episode's first query depends on its policy (eval::EpisodePhases): the
/// home, its check and the passive phase run once; then the child forks a copy of itself per
/// policy, which switches to that policy, runs the queries and hands its rows over in its own
/// file. Each copy is one episode's process, killed past the suite's limits like any other.
/// Where the child has threads when it would fork (a GL driver's, OpenMP's), a copy would
/// inherit locks held by threads it does not have: the child then runs the first episode's
/// queries itself and exits with kRunApart, and the runner runs the others on their own.

#include <sys/types.h>

#include <string>
#include <vector>

#include "eval/episode/episode.h"
#include "eval/run/suite_runner.h"

namespace seekbench::eval {

/// A suite's limits on one episode's process (scenarios::SuiteLimits).
struct EpisodeLimits {
  double timeout_s{1e18};  // wall clock
  double memory_mb{0.0};   // resident; 0: none
};

/// "42s", "3m05s", "1h02m".
std::string FormatDuration(double s);

/// Resident memory of a process in MiB (0 if it is gone).
double ResidentMb(pid_t pid);

/// Why running child `pid`, `wall_s` into its episode, must be killed now, "" if it need not:
/// "wall_timeout: ..." or "memory_limit: ...". Keeps its largest resident size in *peak_rss_mb.
std::string OverLimits(pid_t pid, double wall_s, const EpisodeLimits& limits, double* peak_rss_mb);

/// The failure of a child that exited with `status` (waitpid) without handing rows over.
std::string ExitFailure(int status);

struct GroupEpisode {
  std::string policy;
  std::string result_path;  // its rows (RowsToYaml), renamed into place once complete
  std::string files_base;   // its episode files' path prefix (WriteEpisodeFiles)
};

/// RunEpisodeGroup's exit code when it could not fork: the episodes without a result file are
/// to run on their own.
constexpr int kRunApart = 4;

/// Runs the episodes of `seed` under each policy of `episodes` in this process (a child of the
/// suite runner), sharing their passive phase where there is one and more than one episode;
/// every episode's result file is written, with its failure where it failed (but see
/// kRunApart); never returns.
[[noreturn]] void RunEpisodeGroup(const scenarios::SuiteVariant& variant, long long seed,
                                  const std::vector<GroupEpisode>& episodes,
                                  const AgentModels& models, const SuiteOptions& options,
                                  const EpisodeLimits& limits);

}  // namespace seekbench::eval
