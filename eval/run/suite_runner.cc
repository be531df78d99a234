#include "eval/run/suite_runner.h"

#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <thread>

#include "core/atomic_file.h"
#include "core/code_version.h"
#include "core/error.h"
#include "eval/episode/episode.h"
#include "eval/episode/models.h"
#include "eval/run/episode_group.h"
#include "eval/store/episode_id.h"
#include "eval/store/result_store.h"
#include "eval/store/row_io.h"

namespace seekbench::eval {
namespace fs = std::filesystem;

namespace {

// The episodes of one seed of one variant, under each of `policies`, run by one child
// (eval/run/episode_group.h): one policy, or all those pending that share a passive phase.
struct Job {
  int variant;  // index into suite.variants
  long long seed;
  std::vector<std::string> policies;
};

struct Running {
  Job job;
  pid_t pid;
  std::chrono::steady_clock::time_point start;
  std::chrono::steady_clock::time_point last_progress;  // start, or the last rows handed over
  std::vector<std::string> result_paths;                // per policy
  std::vector<bool> stored;                             // per policy
  double peak_rss_mb{0.0};
};

std::vector<ResultRow> FailedRows(const scenarios::Scenario& scenario, long long seed,
                                  const std::string& reason) {
  std::vector<ResultRow> rows;
  for (const auto& q : PlannedQueries(scenario, seed)) {
    ResultRow r;
    r.query_index = q.index;
    r.query = q.category;
    r.request = q.request;
    r.target_table = q.target_table;
    r.status = RowStatus::kFailure;
    r.failure_reason = reason;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

Shard ParseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard shard;
  try {
    std::size_t used_i = 0, used_n = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    shard.index = std::stoi(text.substr(0, slash), &used_i);
    shard.count = std::stoi(text.substr(slash + 1), &used_n);
    if (used_i != slash || used_n != text.size() - slash - 1) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard '" + text + "': expected i/N, e.g. 0/4");
  }
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw std::invalid_argument("--shard '" + text +
                                "': expected i/N with N >= 1 and 0 <= i < N (shards are "
                                "numbered from 0, like Slurm array tasks)");
  }
  return shard;
}

double SuiteTiming::OverheadFraction() const {
  if (wall_s <= 0.0 || workers < 1) return 0.0;
  return (child_wall_s - episode_s + store_s) / (workers * wall_s);
}

int DefaultWorkers() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

SuiteOutcome RunSuite(const scenarios::Suite& suite, const SuiteOptions& options) {
  // Everything that can fail on bad input is checked before the output folder is touched.
  const AgentModels models = LoadAgentModels(options.models_path);
  for (const auto& v : suite.variants) {
    if (const std::string why = NeedsWordVectors(v.scenario, v.scenario.policies);
        !why.empty() && !models.words) {
      throw std::runtime_error(why + ", and there are no word vectors at " +
                               WordVectorsPath(options.models_path) +
                               " (convert them: seekbench semantics convert --out " +
                               WordVectorsPath(options.models_path) + ")");
    }
  }
  SuiteOutcome outcome;
  outcome.out_dir = options.out_dir.empty() ? "out/" + suite.name : options.out_dir;
  const std::string out_dir = outcome.out_dir;
  if (fs::exists(out_dir) && !fs::is_directory(out_dir)) {
    throw ConfigError("--out " + out_dir + ": a file, not a folder (name a new folder, or one " +
                      "this suite ran into)");
  }
  // A folder of another suite: its store and its settings are not this suite's to change.
  if (fs::is_regular_file(out_dir + "/suite.resolved.yaml")) {
    std::string other;
    try {
      other = YAML::LoadFile(out_dir + "/suite.resolved.yaml")["suite"].as<std::string>();
    } catch (const YAML::Exception& e) {
      throw ConfigError(out_dir + "/suite.resolved.yaml: not a results folder's settings (" +
                        e.what() + "); give another --out");
    }
    if (other != suite.name) {
      throw ConfigError(out_dir + " holds the results of suite '" + other + "', not of '" +
                        suite.name + "': give another --out (or merge the two folders later)");
    }
  }
  // Episodes hand their rows over in .work/<pid of the run>/; a killed run's folder is stale.
  const std::string work_dir = out_dir + "/.work/" + std::to_string(getpid());
  if (fs::is_directory(out_dir + "/.work")) {
    for (const auto& entry : fs::directory_iterator(out_dir + "/.work")) {
      const std::string name = entry.path().filename().string();
      const pid_t pid = static_cast<pid_t>(std::atoll(name.c_str()));
      if (pid > 0 && kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(entry.path());
    }
  }
  fs::create_directories(work_dir);
  const auto remove_work_dir = [&]() {
    fs::remove_all(work_dir);
    std::error_code ignored;
    fs::remove(out_dir + "/.work", ignored);  // only if no other run uses it
  };
  fs::create_directories(out_dir + "/resolved");
  WriteFileAtomically(out_dir + "/suite.resolved.yaml", scenarios::ResolvedSuiteYaml(suite));
  std::vector<std::string> hashes, configs;
  for (const auto& v : suite.variants) {
    fs::create_directories(out_dir + "/episodes/" + v.id);
    configs.push_back(scenarios::ResolvedYaml(v.scenario));
    hashes.push_back(scenarios::ScenarioHash(v.scenario));
    WriteFileAtomically(out_dir + "/resolved/" + v.id + ".yaml", configs.back());
  }
  ResultStore store = ResultStore::Open(out_dir + "/results.sqlite");
  if (options.store_max_pages > 0) store.SetMaxPageCount(options.store_max_pages);
  {
    std::map<std::string, int> other_versions = store.EpisodesPerCodeVersion(suite.name);
    other_versions.erase(CodeVersion());
    for (const auto& [version, n] : other_versions) {
      std::cerr << "seekbench: " << store.path() << " holds " << n << " episodes of suite '"
                << suite.name << "' from code version '" << version << "'; this is '"
                << CodeVersion()
                << "': they are kept apart (rows are keyed by code version) and not reused\n";
    }
  }

  std::vector<Job> jobs;
  int total = 0;  // episodes
  int index = 0;
  for (int vi = 0; vi < static_cast<int>(suite.variants.size()); ++vi) {
    const scenarios::Scenario& sc = suite.variants[vi].scenario;
    // The episodes of a seed share their passive phase: one job per seed (in seed order).
    // A shard then takes whole seeds: the index of a seed's episodes is the seed's.
    const bool share = options.share_passive && sc.passive_learning.wander_s > 0;
    std::map<long long, std::size_t> job_of_seed;
    const int first_index = index;
    for (const auto& policy : sc.policies) {
      for (long long seed = sc.seeds.first; seed <= sc.seeds.last; ++seed, ++index) {
        const long long shard_index = share ? first_index + (seed - sc.seeds.first) : index;
        if (shard_index % options.shard.count != options.shard.index) continue;
        const auto status =
            store.EpisodeStatus(suite.name, hashes[vi], seed, policy, CodeVersion());
        if (status && !(options.rerun_failed && *status == "failed")) {
          ++outcome.episodes_skipped;
          continue;
        }
        ++total;
        if (!share) {
          jobs.push_back({vi, seed, {policy}});
        } else if (const auto it = job_of_seed.find(seed); it != job_of_seed.end()) {
          jobs[it->second].policies.push_back(policy);
        } else {
          job_of_seed[seed] = jobs.size();
          jobs.push_back({vi, seed, {policy}});
        }
      }
    }
    if (share) {
      std::sort(jobs.end() - static_cast<std::ptrdiff_t>(job_of_seed.size()), jobs.end(),
                [](const Job& a, const Job& b) { return a.seed < b.seed; });
    }
  }
  const bool tty = isatty(STDERR_FILENO);
  if (outcome.episodes_skipped > 0) {
    std::cerr << "seekbench: " << outcome.episodes_skipped << " episodes already in "
              << store.path() << ", skipping them"
              << (options.rerun_failed ? " (failed ones are run again)" : "") << "\n";
  }
  const auto suite_start = std::chrono::steady_clock::now();
  std::vector<Running> running;
  std::size_t next = 0;
  int done = 0;
  auto report = [&](const std::string& id, const std::string& status, double wall) {
    ++done;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - suite_start).count();
    const double eta = done > 0 ? elapsed / done * (total - done) : 0.0;
    std::ostringstream line;
    line << "[" << done << "/" << total << "] " << id << ": " << status << " ("
         << FormatDuration(wall) << ")";
    if (tty) {
      char rate[64];
      std::snprintf(rate, sizeof(rate), "%.1f", elapsed > 0 ? done / elapsed * 60.0 : 0.0);
      std::cerr << "\r\033[K" << line.str() << "  | " << outcome.episodes_failed << " failed, "
                << rate << " episodes/min, ETA " << FormatDuration(eta)
                << (done == total ? "\n" : "") << std::flush;
    } else {
      std::cerr << line.str() << "\n";
    }
  };
  auto stop_all = [&]() {
    for (auto& r : running) {
      kill(r.pid, SIGKILL);
      waitpid(r.pid, nullptr, 0);
    }
    running.clear();
    remove_work_dir();
  };
  // Stores episode k of a running job: the rows its result file holds, or failed rows for
  // `failure` when there is none.
  auto store_episode = [&](Running& run, std::size_t k, const std::string& failure) {
    const Job& job = run.job;
    const std::string& policy = job.policies[k];
    const scenarios::SuiteVariant& variant = suite.variants[job.variant];
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - run.last_progress).count();
    run.last_progress = now;
    run.stored[k] = true;
    std::vector<ResultRow> rows;
    std::string episode_failure = failure;
    if (failure.empty()) {
      std::ifstream is(run.result_paths[k]);
      std::stringstream ss;
      ss << is.rdbuf();
      EpisodeTiming timing;
      rows = RowsFromYaml(ss.str(), &episode_failure, &timing);
      outcome.timing.episode_s += timing.episode_s;
      outcome.timing.outputs_s += timing.outputs_s;
    }
    if (rows.empty()) rows = FailedRows(variant.scenario, job.seed, episode_failure);
    EpisodeRecord ep;
    ep.suite = suite.name;
    ep.scenario_hash = hashes[job.variant];
    ep.seed = job.seed;
    ep.policy = policy;
    ep.code_version = CodeVersion();
    ep.config_yaml = configs[job.variant];
    ep.failure_reason = episode_failure;
    ep.variant = variant.id;
    int successes = 0;
    for (auto& row : rows) {
      row.suite = suite.name;
      row.scenario = variant.scenario.name;
      row.scenario_hash = ep.scenario_hash;
      row.variant = variant.id;
      row.params = variant.ParamsJson();
      row.seed = job.seed;
      row.policy = policy;
      row.code_version = CodeVersion();
      successes += row.status == RowStatus::kSuccess;
    }
    ep.status = episode_failure.empty() ? "completed" : "failed";
    ep.wall_time_s =
        rows.empty() || rows.front().wall_time_s == 0 ? wall : rows.front().wall_time_s;
    fs::remove(run.result_paths[k]);
    outcome.timing.child_wall_s += wall;
    try {
      const auto s0 = std::chrono::steady_clock::now();
      store.WriteEpisode(ep, rows);
      outcome.timing.store_s +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    } catch (const std::runtime_error& e) {
      const std::string why =
          "cannot store episode " + EpisodeId(variant.id, policy, job.seed) + ": " + e.what() +
          ". The store keeps the " + std::to_string(outcome.episodes_run) +
          " episodes this run finished before (one transaction each) and everything stored "
          "earlier; free space and run the same command again to resume.";
      stop_all();  // `run` is gone with the others
      throw std::runtime_error(why);
    }
    ++outcome.episodes_run;
    if (!episode_failure.empty()) ++outcome.episodes_failed;
    std::ostringstream st;
    st << successes << "/" << rows.size()
       << (variant.scenario.queries.task == scenarios::Task::kRank ? " ranked right" : " found");
    if (!episode_failure.empty()) st << ", " << episode_failure;
    report(EpisodeId(variant.id, policy, job.seed), st.str(), ep.wall_time_s);
  };
  const int workers = options.workers > 0 ? options.workers : DefaultWorkers();
  EpisodeLimits limits;
  limits.timeout_s = suite.limits.timeout_s;
  limits.memory_mb = suite.limits.memory_mb;
  // A job of several episodes limits each of its episodes itself: it is killed here only when
  // it hands nothing over for a whole episode's time and a margin.
  const double group_margin_s = std::max(1.0, 0.05 * limits.timeout_s);
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < workers) {
      const Job& job = jobs[next++];
      const scenarios::SuiteVariant& variant = suite.variants[job.variant];
      std::vector<GroupEpisode> episodes;
      for (std::size_t k = 0; k < job.policies.size(); ++k) {
        GroupEpisode e;
        e.policy = job.policies[k];
        e.result_path = work_dir + "/" + std::to_string(next) + "_" + std::to_string(k) + ".yaml";
        e.files_base = out_dir + "/episodes/" + EpisodeId(variant.id, e.policy, job.seed);
        fs::remove(e.result_path);
        episodes.push_back(e);
      }
      std::fflush(nullptr);
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
      if (pid == 0) RunEpisodeGroup(variant, job.seed, episodes, models, options, limits);
      Running run{job, pid, std::chrono::steady_clock::now(), {}, {}, {}, 0.0};
      run.last_progress = run.start;
      for (const auto& e : episodes) run.result_paths.push_back(e.result_path);
      run.stored.assign(episodes.size(), false);
      running.push_back(std::move(run));
    }
    // Store the episodes handed over, reap the children that ended (or kill those past their
    // limits).
    bool progressed = false;
    for (auto it = running.begin(); it != running.end();) {
      for (std::size_t k = 0; k < it->stored.size(); ++k) {
        if (!it->stored[k] && fs::exists(it->result_paths[k])) {
          store_episode(*it, k, "");
          progressed = true;
        }
      }
      int status = 0;
      std::string killed;
      if (waitpid(it->pid, &status, WNOHANG) == 0) {
        const bool group = it->stored.size() > 1;
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                          (group ? it->last_progress : it->start))
                                .count();
        EpisodeLimits own = limits;
        if (group) own.timeout_s += group_margin_s;
        killed = OverLimits(it->pid, wall, own, &it->peak_rss_mb);
        if (killed.empty()) {
          ++it;
          continue;
        }
        kill(it->pid, SIGKILL);
        waitpid(it->pid, &status, 0);
      }
      const bool apart = killed.empty() && WIFEXITED(status) && WEXITSTATUS(status) == kRunApart;
      for (std::size_t k = 0; k < it->stored.size(); ++k) {
        if (it->stored[k]) continue;
        const bool handed = killed.empty() && fs::exists(it->result_paths[k]);
        if (!handed && apart) {
          jobs.insert(jobs.begin() + static_cast<std::ptrdiff_t>(next),
                      Job{it->job.variant, it->job.seed, {it->job.policies[k]}});
          continue;
        }
        store_episode(*it, k, handed ? "" : killed.empty() ? ExitFailure(status) : killed);
      }
      it = running.erase(it);
      progressed = true;
    }
    if (!progressed && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  remove_work_dir();
  outcome.timing.workers = workers;
  outcome.timing.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - suite_start).count();
  // This run's rows: the suite's variants, seeds and policies, this code version.
  for (const auto& r : store.Rows(suite.name)) {
    if (r.code_version != CodeVersion()) continue;
    for (std::size_t vi = 0; vi < suite.variants.size(); ++vi) {
      const scenarios::Scenario& sc = suite.variants[vi].scenario;
      if (r.scenario_hash != hashes[vi] || r.seed < sc.seeds.first || r.seed > sc.seeds.last)
        continue;
      if (std::find(sc.policies.begin(), sc.policies.end(), r.policy) == sc.policies.end())
        continue;
      outcome.rows.push_back(r);
      break;
    }
  }
  return outcome;
}

}  // namespace seekbench::eval
