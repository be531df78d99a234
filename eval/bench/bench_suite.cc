// `seekbench bench suite`: the ch. 9 suite at scale; throughput with 1 and N workers; the
// harness's own overhead, against a bare in-process loop of the same episodes.

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/json.h"
#include "eval/bench/bench.h"
#include "eval/episode/episode.h"
#include "eval/episode/judge.h"
#include "eval/episode/load.h"
#include "eval/report/summary_format.h"
#include "eval/run/suite_runner.h"

namespace seekbench::eval {
namespace fs = std::filesystem;

namespace {

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

scenarios::Suite SuiteFor(const BenchSuiteArgs& a, const std::string& seeds) {
  return LoadSuiteFile(a.scenario, {"seeds=" + seeds, "policies=" + a.policies});
}

// `share_passive`: the episodes of a seed share their passive phase (the runner's default);
// off, every episode is the work of one bare RunEpisode.
SuiteOutcome RunFresh(const scenarios::Suite& suite, const BenchSuiteArgs& a,
                      const std::string& out, int workers, bool share_passive) {
  fs::remove_all(out);
  SuiteOptions opt;
  opt.out_dir = out;
  opt.models_path = a.models;
  opt.workers = workers;
  opt.pictures = true;
  opt.share_passive = share_passive;
  return RunSuite(suite, opt);
}

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

}  // namespace

int BenchSuiteVerb(const BenchSuiteArgs& a) {
  const int workers = a.workers > 0 ? a.workers : DefaultWorkers();
  const scenarios::Suite small = SuiteFor(a, a.scaling_seeds);
  const scenarios::Suite full = SuiteFor(a, a.seeds);
  const AgentModels models = LoadAgentModels(a.models);
  const std::string out = a.out.empty() ? "out/bench_suite" : a.out;
  std::ostringstream text;

  // 1. The scaling episodes bare: RunEpisode + Score back to back in one process, no files.
  // That process is a child: a process that ran episodes has threads (OpenMP, llvmpipe), and
  // the suite runner must not fork from it.
  const auto& sc = small.variants.front().scenario;
  const int bare_episodes = static_cast<int>(sc.policies.size() * sc.seeds.count());
  double bare_s = 0.0;
  {
    int pipe_fd[2];
    if (pipe(pipe_fd) != 0) throw std::runtime_error("pipe failed");
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      close(pipe_fd[0]);
      const auto t0 = std::chrono::steady_clock::now();
      for (const auto& policy : sc.policies) {
        for (long long seed = sc.seeds.first; seed <= sc.seeds.last; ++seed) {
          JudgeParams jp;
          jp.exclude_inspection_time = sc.metrics_exclude_inspection_time;
          Score(RunEpisode(sc, seed, policy, models), jp);
        }
      }
      const double s = Since(t0);
      if (write(pipe_fd[1], &s, sizeof(s)) != static_cast<ssize_t>(sizeof(s))) _exit(1);
      _exit(0);
    }
    close(pipe_fd[1]);
    const bool got =
        read(pipe_fd[0], &bare_s, sizeof(bare_s)) == static_cast<ssize_t>(sizeof(bare_s));
    close(pipe_fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!got || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      throw std::runtime_error("bench suite: the bare loop failed");
    }
    std::cerr << "bench suite: bare loop of " << bare_episodes << " episodes: " << Fixed(bare_s, 1)
              << " s\n";
  }
  // 2. The same episodes through the harness, with 1 and with N workers, each episode with its
  // own passive phase as in the bare loop.
  const SuiteOutcome one = RunFresh(small, a, out + "/workers_1", 1, false);
  const SuiteOutcome many =
      RunFresh(small, a, out + "/workers_" + std::to_string(workers), workers, false);
  const double rate_1 = one.episodes_run / one.timing.wall_s * 60.0;
  const double rate_n = many.episodes_run / many.timing.wall_s * 60.0;
  const double scaling = rate_n / (workers * rate_1);
  const double vs_bare = one.timing.wall_s / bare_s - 1.0;
  std::optional<SuiteOutcome> all;
  // 3. The whole suite with N workers, as users run it (a seed's passive phase once).
  if (!a.skip_full) all = RunFresh(full, a, out + "/full", workers, true);

  text << "bench suite: " << a.scenario << ", policies " << a.policies << ", " << workers
       << " workers on " << DefaultWorkers() << " cores\n"
       << "  scaling episodes (seeds " << a.scaling_seeds << ", " << bare_episodes
       << ", each with its own passive phase):\n"
       << "    bare in-process loop      " << Fixed(bare_s, 1) << " s\n"
       << "    harness, 1 worker         " << Fixed(one.timing.wall_s, 1) << " s  ("
       << Fixed(rate_1, 2) << " episodes/min; " << Fixed(100.0 * vs_bare, 1)
       << "% over bare; accounted overhead " << Fixed(100.0 * one.timing.OverheadFraction(), 2)
       << "%)\n"
       << "    harness, " << workers << " workers        " << Fixed(many.timing.wall_s, 1)
       << " s  (" << Fixed(rate_n, 2) << " episodes/min; " << Fixed(scaling, 3) << " x " << workers
       << " x the 1-worker rate; target >= 0.9)\n";
  if (all) {
    const SuiteTiming& t = all->timing;
    text << "  full suite (seeds " << a.seeds << ", a seed's passive phase once, "
         << all->episodes_run << " episodes, " << all->episodes_failed
         << " failed to run): " << Fixed(t.wall_s / 60.0, 1)
         << " min (target <= 30 min on 2 cores); " << Fixed(all->episodes_run / t.wall_s * 60.0, 2)
         << " episodes/min = " << Fixed(all->episodes_run / t.wall_s * 60.0 / (workers * rate_1), 3)
         << " x " << workers << " x the 1-worker rate\n"
         << "    harness overhead " << Fixed(100.0 * t.OverheadFraction(), 2)
         << "% of worker time (target <= 2%): process start/exit and handover "
         << Fixed(t.child_wall_s - t.episode_s - t.outputs_s, 1) << " s, episode files "
         << Fixed(t.outputs_s, 1) << " s, store " << Fixed(t.store_s, 2) << " s, of "
         << Fixed(t.workers * t.wall_s, 0) << " worker-s\n";
  }
  Json j;
  j["bench"] = "suite";
  j["scenario"] = a.scenario;
  j["policies"] = a.policies;
  j["workers"] = workers;
  j["cores"] = DefaultWorkers();
  j["scaling_episodes"] = bare_episodes;
  j["bare_s"] = bare_s;
  j["one_worker_s"] = one.timing.wall_s;
  j["n_workers_s"] = many.timing.wall_s;
  j["episodes_per_min_1"] = rate_1;
  j["episodes_per_min_n"] = rate_n;
  j["scaling_efficiency"] = scaling;
  j["harness_vs_bare"] = vs_bare;
  j["one_worker_overhead"] = one.timing.OverheadFraction();
  if (all) {
    const SuiteTiming& t = all->timing;
    j["full_episodes"] = all->episodes_run;
    j["full_failed"] = all->episodes_failed;
    j["full_wall_s"] = t.wall_s;
    j["full_overhead"] = t.OverheadFraction();
    j["full_scaling_efficiency"] = all->episodes_run / t.wall_s * 60.0 / (workers * rate_1);
    j["full_child_wall_s"] = t.child_wall_s;
    j["full_episode_s"] = t.episode_s;
    j["full_outputs_s"] = t.outputs_s;
    j["full_store_s"] = t.store_s;
  }
  PrintFigures(text.str(), DumpJson(j), a.json, a.json_out);
  return 0;
}

}  // namespace seekbench::eval
