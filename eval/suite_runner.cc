#include "eval/suite_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <thread>

#include "eval/buffer_curve.h"
#include "eval/episode.h"
#include "eval/judge.h"
#include "eval/result_store.h"
#include "eval/row_io.h"
#include "eval/timeline.h"
#include "eval/topdown.h"
#include "eval/train_recognizer.h"
#include "eval/world_picture.h"

#ifndef SEEKBENCH_GIT_VERSION
#define SEEKBENCH_GIT_VERSION "unknown"
#endif

namespace seekbench::eval {
namespace fs = std::filesystem;

const char* CodeVersion() { return SEEKBENCH_GIT_VERSION; }

namespace {

struct Job {
  long long seed;
  std::string policy;
};

struct Running {
  Job job;
  pid_t pid;
  std::chrono::steady_clock::time_point start;
  std::string result_path;
};

std::string EpisodeName(const Job& j) { return j.policy + "_seed" + std::to_string(j.seed); }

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

// The child: run, score, draw, hand the rows over in a file; never returns.
[[noreturn]] void RunChild(const scenarios::Scenario& scenario, const Job& job,
                           const AgentModels& models, const SuiteOptions& opt,
                           const std::string& out_dir, const std::string& result_path) {
  int code = 0;
  std::string text;
  try {
    const EpisodeTrace trace = RunEpisode(scenario, job.seed, job.policy, models);
    JudgeParams jp;
    jp.exclude_inspection_time = scenario.metrics_exclude_inspection_time;
    const std::vector<ResultRow> rows = Score(trace, jp);
    {
      // What the agent believed at the end: its world model.
      std::ofstream(out_dir + "/episodes/" + EpisodeName(job) + ".world.json")
          << trace.world_model.ToJson() << "\n";
      // The executive's timeline, one event a line, next to the picture.
      WriteTimeline(trace, out_dir + "/episodes/" + EpisodeName(job) + ".timeline.txt");
      // The PLSA's buffer curve (thesis ch. 4 Fig. 9), from what the robot learned.
      if (models.words && !trace.learned_images.empty()) {
        WriteBufferCsv(BufferCurve(trace, *models.words), trace.spec,
                       out_dir + "/episodes/" + EpisodeName(job) + ".buffer.csv");
      }
    }
    if (opt.pictures) {
      WriteWorldModelPicture(trace.world_model, trace.spec.footprint,
                             scenario.name + " / " + job.policy + " / seed " +
                                 std::to_string(job.seed) + ": the agent's world model",
                             out_dir + "/episodes/" + EpisodeName(job) + ".world.png");
      WriteTopDown(trace,
                   scenario.name + " / " + job.policy + " / seed " + std::to_string(job.seed),
                   out_dir + "/episodes/" + EpisodeName(job) + ".png");
    }
    text = RowsToYaml(rows, trace.failure_reason);
  } catch (const std::exception& e) {
    text = RowsToYaml({}, std::string("error: ") + e.what());
    code = 3;
  }
  {
    std::ofstream os(result_path + ".tmp");
    os << text;
  }
  std::rename((result_path + ".tmp").c_str(), result_path.c_str());
  std::fflush(nullptr);
  _exit(code);
}

std::vector<ResultRow> FailedRows(const scenarios::Scenario& scenario, const Job& job,
                                  const std::string& reason) {
  std::vector<ResultRow> rows;
  for (const auto& q : PlannedQueries(scenario, job.seed)) {
    ResultRow r;
    r.query_index = q.index;
    r.query = q.category;
    r.request = q.request;
    r.target_table = q.target_table;
    r.status = "failure";
    r.failure_reason = reason;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

SuiteOutcome RunSuite(const scenarios::Scenario& scenario, const SuiteOptions& options) {
  // Everything that can fail on bad input is checked before the output folder is touched.
  const AgentModels models = LoadAgentModels(options.models_path);
  if (const std::string why = NeedsWordVectors(scenario, scenario.policies);
      !why.empty() && !models.words) {
    throw std::runtime_error(why + ", and there are no word vectors at " +
                             WordVectorsPath(options.models_path) +
                             " (convert them: seekbench semantics convert --out " +
                             WordVectorsPath(options.models_path) + ")");
  }
  SuiteOutcome outcome;
  outcome.out_dir = options.out_dir.empty() ? "out/" + scenario.name : options.out_dir;
  const std::string out_dir = outcome.out_dir;
  fs::create_directories(out_dir + "/episodes");
  fs::create_directories(out_dir + "/.work");
  {
    std::ofstream os(out_dir + "/scenario.resolved.yaml.tmp");
    os << scenarios::ResolvedYaml(scenario);
  }
  fs::rename(out_dir + "/scenario.resolved.yaml.tmp", out_dir + "/scenario.resolved.yaml");
  ResultStore store = ResultStore::Open(out_dir + "/results.sqlite");
  const std::string hash = scenarios::ScenarioHash(scenario);
  const std::string config = scenarios::ResolvedYaml(scenario);

  std::vector<Job> jobs;
  for (const auto& policy : scenario.policies) {
    for (long long seed = scenario.seeds.first; seed <= scenario.seeds.last; ++seed) {
      if (store.HasEpisode(scenario.name, hash, seed, policy, CodeVersion())) {
        ++outcome.episodes_skipped;
      } else {
        jobs.push_back({seed, policy});
      }
    }
  }
  const bool tty = isatty(STDERR_FILENO);
  const int total = static_cast<int>(jobs.size());
  if (outcome.episodes_skipped > 0) {
    std::cerr << "seekbench: " << outcome.episodes_skipped << " episodes already in "
              << store.path() << ", skipping them\n";
  }
  const auto suite_start = std::chrono::steady_clock::now();
  std::vector<Running> running;
  std::size_t next = 0;
  int done = 0;
  auto report = [&](const Job& job, const std::string& status, double wall) {
    ++done;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - suite_start).count();
    const double eta = done > 0 ? elapsed / done * (total - done) : 0.0;
    std::ostringstream line;
    line << "[" << done << "/" << total << "] " << EpisodeName(job) << ": " << status << " ("
         << FormatDuration(wall) << ")";
    if (tty) {
      std::cerr << "\r\033[K" << line.str() << "  ETA " << FormatDuration(eta)
                << (done == total ? "\n" : "") << std::flush;
    } else {
      std::cerr << line.str() << "\n";
    }
  };
  const int workers = std::max(1, options.workers);
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < workers) {
      const Job job = jobs[next++];
      const std::string result_path = out_dir + "/.work/" + EpisodeName(job) + ".yaml";
      fs::remove(result_path);
      std::fflush(nullptr);
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
      if (pid == 0) RunChild(scenario, job, models, options, out_dir, result_path);
      running.push_back({job, pid, std::chrono::steady_clock::now(), result_path});
    }
    // Reap one finished child (or kill one past its wall-clock limit).
    bool reaped = false;
    for (auto it = running.begin(); it != running.end() && !reaped;) {
      int status = 0;
      const pid_t r = waitpid(it->pid, &status, WNOHANG);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - it->start).count();
      if (r == 0 && wall > options.episode_wall_timeout_s) {
        kill(it->pid, SIGKILL);
        waitpid(it->pid, &status, 0);
        status = -1;
      } else if (r == 0) {
        ++it;
        continue;
      }
      std::vector<ResultRow> rows;
      std::string episode_failure;
      if (status == -1) {
        episode_failure = "wall_timeout: killed after " + FormatDuration(wall);
      } else if (WIFSIGNALED(status)) {
        episode_failure = std::string("crash: signal ") + std::to_string(WTERMSIG(status)) + " (" +
                          strsignal(WTERMSIG(status)) + ")";
      } else {
        std::ifstream is(it->result_path);
        std::stringstream ss;
        ss << is.rdbuf();
        if (!is) {
          episode_failure =
              "crash: exit " + std::to_string(WEXITSTATUS(status)) + " without a result";
        } else {
          rows = RowsFromYaml(ss.str(), &episode_failure);
        }
      }
      if (rows.empty()) rows = FailedRows(scenario, it->job, episode_failure);
      EpisodeRecord ep;
      ep.suite = scenario.name;
      ep.scenario_hash = hash;
      ep.seed = it->job.seed;
      ep.policy = it->job.policy;
      ep.code_version = CodeVersion();
      ep.config_yaml = config;
      ep.failure_reason = episode_failure;
      int successes = 0;
      for (auto& row : rows) {
        row.suite = scenario.name;
        row.scenario = scenario.name;
        row.scenario_hash = hash;
        row.seed = it->job.seed;
        row.policy = it->job.policy;
        row.code_version = CodeVersion();
        successes += row.status == "success";
      }
      ep.status = episode_failure.empty() ? "completed" : "failed";
      ep.wall_time_s = rows.empty() ? wall : rows.front().wall_time_s;
      store.WriteEpisode(ep, rows);
      fs::remove(it->result_path);
      ++outcome.episodes_run;
      std::ostringstream st;
      st << successes << "/" << rows.size() << (scenario.queries.task == "rank" ? " ranked right" : " found");
      if (!episode_failure.empty()) st << ", " << episode_failure;
      report(it->job, st.str(), wall);
      it = running.erase(it);
      reaped = true;
    }
    if (!reaped && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  fs::remove_all(out_dir + "/.work");
  // This run's rows: the requested seeds and policies, this scenario and code version.
  for (const auto& r : store.Rows(scenario.name)) {
    if (r.scenario_hash != hash || r.code_version != CodeVersion()) continue;
    if (r.seed < scenario.seeds.first || r.seed > scenario.seeds.last) continue;
    if (std::find(scenario.policies.begin(), scenario.policies.end(), r.policy) ==
        scenario.policies.end())
      continue;
    outcome.rows.push_back(r);
  }
  return outcome;
}

}  // namespace seekbench::eval
