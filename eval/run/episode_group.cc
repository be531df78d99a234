#include "eval/run/episode_group.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "core/atomic_file.h"
#include "eval/episode/judge.h"
#include "eval/replay/replay_log.h"
#include "eval/report/episode_files.h"
#include "eval/store/row_io.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The names of this process's threads other than the calling one.
std::vector<std::string> OtherThreads() {
  std::vector<std::string> names;
  const std::string self = std::to_string(gettid());
  for (const auto& task : fs::directory_iterator("/proc/self/task")) {
    if (task.path().filename() == self) continue;
    std::ifstream is(task.path() / "comm");
    std::string name;
    std::getline(is, name);
    names.push_back(name);
  }
  return names;
}

void WriteResult(const std::string& path, const std::string& text) {
  WriteFileAtomically(path, text);
}

// An episode's process state: the replay recorder its hooks feed, and the episode.
struct Recorded {
  Recorded(const scenarios::SuiteVariant& variant, long long seed, const std::string& policy,
           const AgentModels& models, const SuiteOptions& options)
      : replay(options.replay_hz) {
    if (options.replay_hz > 0) {
      hooks.on_tick = [this](const sim::World& world, double t) {
        replay.Record(world.model(), world.data(), t);
      };
      if (options.replay_sensors) {
        hooks.on_observation = [this](const Observation& obs) { replay.RecordObservation(obs); };
      }
    }
    phases.emplace(variant.scenario, seed, policy, models, hooks);
  }
  Recorded(const Recorded&) = delete;
  Recorded& operator=(const Recorded&) = delete;

  ReplayRecorder replay;
  EpisodeHooks hooks;
  std::optional<EpisodePhases> phases;
};

// Runs the queries of a prepared episode, scores them, writes the episode's files and its
// result; `prepare_s`: the wall time of its preparation to account to it (EpisodeTiming).
// The exit code.
int FinishEpisode(Recorded* r, const scenarios::SuiteVariant& variant, long long seed,
                  const GroupEpisode& e, const AgentModels& models, const SuiteOptions& options,
                  double prepare_s) {
  int code = 0;
  std::string text;
  try {
    const auto t0 = Clock::now();
    const EpisodeTrace trace = r->phases->Queries();
    JudgeParams jp;
    jp.exclude_inspection_time = variant.scenario.metrics_exclude_inspection_time;
    const std::vector<ResultRow> rows = Score(trace, jp);
    EpisodeTiming timing;
    timing.episode_s = prepare_s + Since(t0);
    const auto t1 = Clock::now();
    WriteEpisodeFiles(trace, variant, e.policy, seed, models,
                      options.replay_hz > 0 ? &r->replay : nullptr, options.pictures, e.files_base);
    timing.outputs_s = Since(t1);
    text = RowsToYaml(rows, trace.failure_reason, timing);
  } catch (const std::exception& ex) {
    text = RowsToYaml({}, std::string("error: ") + ex.what());
    code = 3;
  }
  WriteResult(e.result_path, text);
  return code;
}

// A whole episode in this process.
[[noreturn]] void RunAlone(const scenarios::SuiteVariant& variant, long long seed,
                           const GroupEpisode& e, const AgentModels& models,
                           const SuiteOptions& options) {
  int code = 3;
  try {
    const auto t0 = Clock::now();
    Recorded r(variant, seed, e.policy, models, options);
    r.phases->Prepare();
    code = FinishEpisode(&r, variant, seed, e, models, options, Since(t0));
  } catch (const std::exception& ex) {
    WriteResult(e.result_path, RowsToYaml({}, std::string("error: ") + ex.what()));
  }
  std::fflush(nullptr);
  _exit(code);
}

}  // namespace

std::string FormatDuration(double s) {
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof(buf), "%dh%02dm", int(s / 3600), int(std::fmod(s, 3600) / 60));
  else if (s >= 60)
    std::snprintf(buf, sizeof(buf), "%dm%02ds", int(s / 60), int(std::fmod(s, 60)));
  else
    std::snprintf(buf, sizeof(buf), "%.0fs", s);
  return buf;
}

double ResidentMb(pid_t pid) {
  std::ifstream is("/proc/" + std::to_string(pid) + "/statm");
  long long size = 0, resident = 0;
  if (!(is >> size >> resident)) return 0.0;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

std::string OverLimits(pid_t pid, double wall_s, const EpisodeLimits& limits, double* peak_rss_mb) {
  const double rss = ResidentMb(pid);
  *peak_rss_mb = std::max(*peak_rss_mb, rss);
  if (wall_s > limits.timeout_s) return "wall_timeout: killed after " + FormatDuration(wall_s);
  if (limits.memory_mb > 0 && rss > limits.memory_mb) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "memory_limit: killed at %.0f MiB resident (limit %.0f MiB)",
                  rss, limits.memory_mb);
    return buf;
  }
  return "";
}

std::string ExitFailure(int status) {
  if (WIFSIGNALED(status)) {
    std::string why = std::string("crash: signal ") + std::to_string(WTERMSIG(status)) + " (" +
                      strsignal(WTERMSIG(status)) + ")";
    if (WTERMSIG(status) == SIGKILL) why += ", perhaps the kernel's OOM killer";
    return why;
  }
  return "crash: exit " + std::to_string(WEXITSTATUS(status)) + " without a result";
}

void RunEpisodeGroup(const scenarios::SuiteVariant& variant, long long seed,
                     const std::vector<GroupEpisode>& episodes, const AgentModels& models,
                     const SuiteOptions& options, const EpisodeLimits& limits) {
  if (episodes.size() == 1) RunAlone(variant, seed, episodes.front(), models, options);
  const auto t0 = Clock::now();
  std::optional<Recorded> shared;
  bool share = variant.scenario.passive_learning.wander_s > 0;
  if (share) {
    // Mesa's software renderer draws on the calling thread and keeps no disk cache thread:
    // a process with other threads cannot be forked safely (the copies would wait forever on
    // locks those threads held). Read when the first GL context is made, in Prepare.
    setenv("LP_NUM_THREADS", "0", 1);
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    try {
      shared.emplace(variant, seed, episodes.front().policy, models, options);
      shared->phases->Prepare();
      shared->phases->ReleaseCamera();
    } catch (const std::exception& ex) {
      for (const auto& e : episodes) {
        WriteResult(e.result_path, RowsToYaml({}, std::string("error: ") + ex.what()));
      }
      std::fflush(nullptr);
      _exit(3);
    }
    if (options.thread_at_fork) std::thread([] { pause(); }).detach();
    if (const auto threads = OtherThreads(); !threads.empty()) {
      std::string names;
      for (const auto& n : threads) names += (names.empty() ? "" : ", ") + n;
      std::fprintf(stderr,
                   "seekbench: seed %lld of %s: threads left after the passive phase (%s); its "
                   "other episodes run on their own\n",
                   seed, variant.id.c_str(), names.c_str());
      FinishEpisode(&*shared, variant, seed, episodes.front(), models, options, Since(t0));
      std::fflush(nullptr);
      _exit(kRunApart);
    }
  }
  const double prepare_s = share ? Since(t0) : 0.0;
  const pid_t group = getpid();
  for (std::size_t k = 0; k < episodes.size(); ++k) {
    const GroupEpisode& e = episodes[k];
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
      // A copy dies with the group (the runner kills the group past its limits).
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != group) _exit(1);
      if (!share) RunAlone(variant, seed, e, models, options);
      int code = 3;
      try {
        shared->phases->SwitchPolicy(e.policy);
        // The passive phase ran once: its time is the first episode's in the suite's
        // accounting (SuiteTiming), and every episode's in its own row's wall time.
        code = FinishEpisode(&*shared, variant, seed, e, models, options, k == 0 ? prepare_s : 0.0);
      } catch (const std::exception& ex) {
        WriteResult(e.result_path, RowsToYaml({}, std::string("error: ") + ex.what()));
      }
      std::fflush(nullptr);
      _exit(code);
    }
    std::string failure = pid < 0 ? std::string("crash: fork failed: ") + std::strerror(errno) : "";
    const auto start = Clock::now();
    double peak_rss_mb = 0.0;
    int status = 0;
    while (pid > 0) {
      if (waitpid(pid, &status, WNOHANG) == pid) break;
      failure = OverLimits(pid, prepare_s + Since(start), limits, &peak_rss_mb);
      if (!failure.empty()) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (!fs::exists(e.result_path)) {
      WriteResult(e.result_path, RowsToYaml({}, failure.empty() ? ExitFailure(status) : failure));
    }
  }
  std::fflush(nullptr);
  _exit(0);
}

}  // namespace seekbench::eval
