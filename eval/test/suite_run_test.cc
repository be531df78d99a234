// Suites as a user runs them: workers and shards give the same rows, a suite killed with
// SIGKILL resumes to the same store, limits become recorded failures, bad input fails clearly.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <random>
#include <regex>
#include <sstream>
#include <thread>

#include "eval/episode/episode.h"
#include "eval/episode/load.h"
#include "eval/replay/replay_log.h"
#include "eval/store/result_store.h"
#include "eval/test/cli_run.h"
#include "robots/shelly.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace {
namespace fs = std::filesystem;

using testing::Rows;
using testing::RunCli;
constexpr const char* kViewer = SEEKBENCH_VIEW_BINARY;

std::string Dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/suite_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A small suite: 2 sweep points x 2 policies x 2 seeds, one query an episode.
std::string WriteSuite(const std::string& dir, const std::string& episode = "{timeout_s: 300}") {
  std::ofstream(dir + "/small.yaml")
      << "name: small\nrobot: {camera: {width: 320, height: 240}}\nqueries: {count: 1}\n";
  std::ofstream(dir + "/suite.yaml")
      << "suite: small_suite\nscenarios: [small.yaml]\nseeds: 0..1\npolicies: [tsp, random]\n"
         "sweep:\n  scene.objects_per_table: [1, 2]\nepisode: "
      << episode << "\n";
  return dir + "/suite.yaml";
}

std::string Models() { return std::string(" --models ") + testing::kModels; }

TEST(SuiteRunTest, WorkersShardsAndMergeGiveTheSameRows) {
  const std::string dir = Dir("workers");
  const std::string suite = WriteSuite(dir);
  const auto one = RunCli("suite run " + suite + Models() + " --workers 1 --out " + dir + "/w1");
  ASSERT_EQ(one.code, 0) << one.err;
  // Two workers, logging sensor frames too: neither changes a row.
  const auto two =
      RunCli("suite run " + suite + Models() + " --workers 2 --log-sensors --out " + dir + "/w2");
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_GT(fs::file_size(dir + "/w2/episodes/small~objects_per_table=1/tsp_seed0.replay"),
            2 * fs::file_size(dir + "/w1/episodes/small~objects_per_table=1/tsp_seed0.replay"));
  const std::string reference = Rows(dir + "/w1");
  EXPECT_EQ(std::count(reference.begin(), reference.end(), '\n'), 8);
  EXPECT_NE(reference.find(R"("variant":"small~objects_per_table=2")"), std::string::npos);
  EXPECT_NE(reference.find(R"("params":"{\"scene.objects_per_table\":2}")"), std::string::npos)
      << reference;
  EXPECT_EQ(Rows(dir + "/w2"), reference);
  for (int i = 0; i < 3; ++i) {
    const auto s = RunCli("suite run " + suite + Models() + " --shard " + std::to_string(i) +
                          "/3 --out " + dir + "/s" + std::to_string(i));
    ASSERT_EQ(s.code, 0) << s.err;
  }
  const auto merged =
      RunCli("merge " + dir + "/s0 " + dir + "/s1 " + dir + "/s2 --out " + dir + "/merged");
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(Rows(dir + "/merged"), reference);
  EXPECT_TRUE(fs::exists(dir + "/merged/report.md"));
  EXPECT_TRUE(fs::exists(dir + "/merged/episodes/small~objects_per_table=1/tsp_seed0.png"));
  // The report names the sweep and compares the policies paired.
  const std::string report = testing::Slurp(dir + "/w1/report.md");
  EXPECT_NE(report.find("## Over the sweep (`scene.objects_per_table`)"), std::string::npos);
  EXPECT_NE(report.find("## Paired comparisons"), std::string::npos);
  EXPECT_NE(report.find("| time_to_container_s (s) | tsp − random |"), std::string::npos) << report;
}

TEST(SuiteRunTest, SigkillAtRandomPointsThenResumeGivesTheSameStore) {
  const std::string dir = Dir("kill");
  const std::string suite = WriteSuite(dir);
  const auto ref = RunCli("suite run " + suite + Models() + " --workers 2 --out " + dir + "/ref");
  ASSERT_EQ(ref.code, 0) << ref.err;
  const std::string out = dir + "/killed";
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> delay_ms(300, 2500);
  for (int k = 0; k < 4; ++k) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      setpgid(0, 0);  // the suite and its episodes: killed together, as when a node dies
      const std::string models = testing::kModels;
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, 1);
      dup2(null, 2);
      execl(testing::kSeekbench, "seekbench", "suite", "run", suite.c_str(), "--models",
            models.c_str(), "--workers", "2", "--out", out.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    setpgid(pid, pid);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    kill(-pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    // Between kills the store is whole: every stored episode has all its rows.
    if (fs::exists(out + "/results.sqlite")) {
      const ResultStore store = ResultStore::Open(out + "/results.sqlite");
      EXPECT_EQ(store.AllRows().size(), store.Episodes().size()) << "kill " << k;
    }
  }
  const auto resumed = RunCli("suite run " + suite + Models() + " --workers 2 --out " + out);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(Rows(out), Rows(dir + "/ref"));
  const ResultStore store = ResultStore::Open(out + "/results.sqlite");
  EXPECT_EQ(store.Episodes().size(), 8u);
}

TEST(SuiteRunTest, LimitsBecomeRecordedFailuresAndRerunFailedRetriesThem) {
  const std::string dir = Dir("limits");
  const std::string suite = WriteSuite(dir, "{timeout_s: 300, memory_mb: 1}");
  const auto r = RunCli("suite run " + suite + Models() + " --out " + dir + "/out");
  ASSERT_EQ(r.code, 0) << r.err;  // failed episodes are results, not errors
  EXPECT_NE(r.err.find("8 failed to run"), std::string::npos) << r.err;
  std::string rows = Rows(dir + "/out");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 8);
  EXPECT_NE(rows.find(R"("failure_reason":"memory_limit: killed at)"), std::string::npos) << rows;
  // A plain rerun keeps the failures; --rerun-failed with a looser limit runs them again.
  WriteSuite(dir, "{timeout_s: 300, memory_mb: 8000}");
  const auto again = RunCli("suite run " + suite + Models() + " --out " + dir + "/out");
  EXPECT_NE(again.err.find("8 episodes already in"), std::string::npos) << again.err;
  const auto rerun =
      RunCli("suite run " + suite + Models() + " --rerun-failed --out " + dir + "/out");
  ASSERT_EQ(rerun.code, 0) << rerun.err;
  EXPECT_NE(rerun.err.find("8 episodes run (0 failed to run)"), std::string::npos) << rerun.err;
  rows = Rows(dir + "/out");
  EXPECT_EQ(rows.find("memory_limit"), std::string::npos) << rows;
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 8);
  // A wall-clock timeout: three queries take longer than a second.
  std::ofstream(dir + "/slow.yaml") << "name: slow\nrobot: {camera: {width: 320, height: 240}}\n"
                                       "queries: {count: 3}\n";
  std::ofstream(dir + "/slow_suite.yaml")
      << "suite: slow\nscenarios: [slow.yaml]\nseeds: 0\npolicies: [tsp]\n"
         "episode: {timeout_s: 1}\n";
  const auto slow =
      RunCli("suite run " + dir + "/slow_suite.yaml" + Models() + " --out " + dir + "/slow");
  ASSERT_EQ(slow.code, 0) << slow.err;
  rows = Rows(dir + "/slow");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 3);  // every planned query, failed
  EXPECT_NE(rows.find(R"("failure_reason":"wall_timeout: killed after)"), std::string::npos)
      << rows;
}

// Every file of the episodes' folder of `out`, name and bytes.
std::map<std::string, std::string> EpisodeFiles(const std::string& out) {
  std::map<std::string, std::string> files;
  for (const auto& f : fs::recursive_directory_iterator(out + "/episodes")) {
    if (f.is_regular_file()) {
      files[fs::relative(f.path(), out).string()] = testing::Slurp(f.path().string());
    }
  }
  return files;
}

TEST(SuiteRunTest, ThePassivePhaseRunsOncePerSeedWithTheSameRowsAndFiles) {
  const std::string dir = Dir("shared");
  std::ofstream(dir + "/learn.yaml")
      << "name: learn\nrobot: {camera: {width: 320, height: 240}}\nqueries: {count: 1, start: "
         "random}\npassive_learning: {wander_s: 30, buffer_images: 4}\nseeds: 0..1\n"
         "policies: [tsp, random, ground_truth]\n";
  const auto shared =
      RunCli("run " + dir + "/learn.yaml" + Models() + " --workers 2 --out " + dir + "/shared");
  ASSERT_EQ(shared.code, 0) << shared.err;
  EXPECT_EQ(shared.err.find("threads left"), std::string::npos) << shared.err;
  const auto alone = RunCli("run " + dir + "/learn.yaml" + Models() +
                            " --workers 2 --no-shared-passive --out " + dir + "/alone");
  ASSERT_EQ(alone.code, 0) << alone.err;
  const std::string rows = Rows(dir + "/alone");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 6);
  EXPECT_EQ(Rows(dir + "/shared"), rows);
  // The timelines (the passive phase's events too), replay logs and pictures are the same
  // bytes.
  const auto files = EpisodeFiles(dir + "/alone");
  EXPECT_GE(files.size(), 6u * 3u);
  EXPECT_EQ(EpisodeFiles(dir + "/shared"), files);
  EXPECT_NE(files.at("episodes/learn/random_seed1.timeline.txt").find("wandering 30 s"),
            std::string::npos);
  // A process with another thread is not forked: its first episode ends in it, the others run
  // on their own.
  const auto apart = RunCli("run " + dir + "/learn.yaml" + Models() +
                            " --workers 2 --test-thread-at-fork --out " + dir + "/apart");
  ASSERT_EQ(apart.code, 0) << apart.err;
  EXPECT_NE(apart.err.find("other episodes run on their own"), std::string::npos) << apart.err;
  EXPECT_NE(apart.err.find("6 episodes run (0 failed to run)"), std::string::npos) << apart.err;
  EXPECT_EQ(Rows(dir + "/apart"), rows);
  // Each copy is an episode's process under the suite's limits.
  std::ofstream(dir + "/limited.yaml") << "suite: limited\nscenarios: [learn.yaml]\nseeds: 0\n"
                                          "episode: {timeout_s: 300, memory_mb: 1}\n";
  const auto limited =
      RunCli("suite run " + dir + "/limited.yaml" + Models() + " --out " + dir + "/limited");
  ASSERT_EQ(limited.code, 0) << limited.err;
  const std::string failed = Rows(dir + "/limited");
  EXPECT_EQ(std::count(failed.begin(), failed.end(), '\n'), 3);
  std::size_t killed = 0;
  for (std::size_t at = 0; (at = failed.find("memory_limit: killed at", at)) != std::string::npos;
       ++at) {
    ++killed;
  }
  EXPECT_EQ(killed, 3u) << failed;
}

// An episode of suite small_suite from another code version ("v0-old").
void WriteOldEpisode(const std::string& store_path) {
  ResultStore store = ResultStore::Open(store_path);
  EpisodeRecord old;
  old.suite = "small_suite";
  old.scenario_hash = "0123456789abcdef";
  old.policy = "tsp";
  old.code_version = "v0-old";
  old.config_yaml = "{}";
  old.status = "completed";
  store.WriteEpisode(old, {});
}

TEST(SuiteRunTest, BadInputFailsClearlyAndLeavesTheStoreConsistent) {
  const std::string dir = Dir("bad");
  WriteSuite(dir);
  struct Case {
    std::string yaml, expect;
  };
  const Case cases[] = {
      {"suite: s\nscenarios:\n  - small.yaml\n  - nowhere.yaml\n",
       "bad_missing.yaml:4: key 'scenarios[1]': expected a scenario file that exists"},
      {"suite: s\nscenarios: [small.yaml]\nsweep:\n  scene.nope: [1, 2]\n",
       "bad_sweep.yaml:4: key 'sweep.scene.nope' (value 1)"},
      {"suite: s\nscenarios: [small.yaml]\nsweep:\n  queries.count: []\n",
       "bad_empty.yaml:4: key 'sweep.queries.count': expected a non-empty list"},
      {"suite: s\nscenarios: [small.yaml]\nepisode: {timeout: 3}\n",
       "bad_episode.yaml:3: key 'episode.timeout': unknown key"},
  };
  const char* names[] = {"bad_missing.yaml", "bad_sweep.yaml", "bad_empty.yaml",
                         "bad_episode.yaml"};
  for (int i = 0; i < 4; ++i) {
    std::ofstream(dir + "/" + names[i]) << cases[i].yaml;
    const auto r = RunCli("suite run " + dir + "/" + names[i] + Models() + " --out " + dir + "/o");
    EXPECT_EQ(r.code, 2) << names[i] << ": " << r.err;
    EXPECT_NE(r.err.find(cases[i].expect), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/o")) << names[i];
  }
  for (const char* shard : {"3/2", "0/0", "-1/2", "1", "a/b"}) {
    const auto r = RunCli("suite run " + dir + "/suite.yaml --shard " + shard + Models() +
                          " --out " + dir + "/o");
    EXPECT_EQ(r.code, 2) << shard << ": " << r.err;
    EXPECT_NE(r.err.find("--shard '" + std::string(shard) + "'"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/o"));
  }
  // A full disk: the store cannot grow, the run stops with a clear message, and what is
  // stored stays whole; freeing space (no cap) resumes.
  const std::string full = dir + "/full";
  const auto f =
      RunCli("suite run " + dir + "/suite.yaml --store-max-pages 1" + Models() + " --out " + full);
  EXPECT_EQ(f.code, 1) << f.err;
  EXPECT_NE(f.err.find("database or disk is full"), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("run the same command again to resume"), std::string::npos) << f.err;
  {
    const ResultStore store = ResultStore::Open(full + "/results.sqlite");
    EXPECT_EQ(store.AllRows().size(), store.Episodes().size());
  }
  EXPECT_FALSE(fs::exists(full + "/.work"));
  const auto resumed = RunCli("suite run " + dir + "/suite.yaml" + Models() + " --out " + full);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  // A store holding another code version's episodes: said so; both are kept, keyed apart.
  WriteOldEpisode(full + "/results.sqlite");
  const auto other = RunCli("suite run " + dir + "/suite.yaml" + Models() + " --out " + full);
  ASSERT_EQ(other.code, 0) << other.err;
  EXPECT_NE(other.err.find("from code version 'v0-old'"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("8 episodes already in"), std::string::npos) << other.err;
  // Merging stores of different code versions is refused unless asked for.
  const std::string old_dir = dir + "/old";
  fs::create_directories(old_dir);
  fs::copy(full + "/suite.resolved.yaml", old_dir + "/suite.resolved.yaml");
  fs::copy(full + "/resolved", old_dir + "/resolved");
  WriteOldEpisode(old_dir + "/results.sqlite");
  const auto mixed = RunCli("merge " + full + " " + old_dir + " --out " + dir + "/m");
  EXPECT_EQ(mixed.code, 2) << mixed.err;
  EXPECT_NE(mixed.err.find("several code versions"), std::string::npos) << mixed.err;
  EXPECT_FALSE(fs::exists(dir + "/m"));
}

TEST(ReplayTest, TheLogReplaysTheTrueTrajectory) {
  const std::string dir = Dir("replay_unit");
  WriteSuite(dir);
  const auto scenario = LoadScenarioFile(dir + "/small.yaml", {});
  const AgentModels models = LoadAgentModels(testing::kModels);
  ReplayRecorder recorder(10.0);
  EpisodeHooks hooks;
  hooks.on_tick = [&](const sim::World& w, double t) { recorder.Record(w.model(), w.data(), t); };
  std::vector<RgbdFrame> seen;  // the first RGB-D frames the agent received
  std::vector<LaserScan> scans;
  hooks.on_observation = [&](const Observation& obs) {
    recorder.RecordObservation(obs);
    if (obs.rgbd && seen.size() < 3) seen.push_back(*obs.rgbd);
    if (!obs.base_scan.ranges_m.empty()) scans.push_back(obs.base_scan);
  };
  const EpisodeTrace trace = RunEpisode(scenario, 0, "tsp", models, hooks);
  ASSERT_GT(recorder.frames(), 50u);
  const std::string path = ::testing::TempDir() + "/replay_unit.replay";
  recorder.Write(path, scenarios::ResolvedYaml(scenario), 0, "tsp", "small", trace);
  const ReplayLog log = ReadReplayLog(path);
  EXPECT_EQ(log.frames.size(), recorder.frames());
  EXPECT_EQ(log.policy, "tsp");
  ASSERT_EQ(log.queries.size(), trace.queries.size());
  EXPECT_EQ(log.queries[0].request, trace.queries[0].request);
  EXPECT_EQ(log.events.size(), trace.events.size());
  // Put each frame into a fresh model of the same home: the base is where the run had it.
  sim::World world(EpisodeMjcf(scenario, EpisodeScene(scenario, 0)), robots::ShellyParams{});
  int compared = 0;
  for (const auto& sample : trace.trajectory) {
    const std::size_t f = log.FrameAt(sample.stamp_s);
    if (std::abs(log.frames[f].stamp_s - sample.stamp_s) > 1e-9) continue;
    ApplyReplayState(log.frames[f], world.model(), world.data());
    const Pose2 p = world.BasePose();
    EXPECT_NEAR(p.x_m, sample.truth.x_m, 1e-4) << sample.stamp_s;
    EXPECT_NEAR(p.y_m, sample.truth.y_m, 1e-4) << sample.stamp_s;
    ++compared;
  }
  EXPECT_GT(compared, 50);
  // The sensor frames are what the agent received: depth to the millimetre, RGB through JPEG.
  ASSERT_EQ(log.camera.size(), recorder.camera_frames());
  ASSERT_GE(log.camera.size(), seen.size());
  ASSERT_FALSE(seen.empty());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const RgbdFrame f = DecodeCameraFrame(log.camera[i]);
    EXPECT_EQ(f.stamp_s, seen[i].stamp_s);
    ASSERT_EQ(f.rgb.width, seen[i].rgb.width);
    ASSERT_EQ(f.depth.depth_m.size(), seen[i].depth.depth_m.size());
    EXPECT_TRUE(f.X_BC.isApprox(seen[i].X_BC, 1e-12));
    EXPECT_EQ(f.intrinsics.fx, seen[i].intrinsics.fx);
    double rgb_error = 0;
    for (std::size_t k = 0; k < f.rgb.data.size(); ++k)
      rgb_error += std::abs(int(f.rgb.data[k]) - int(seen[i].rgb.data[k]));
    EXPECT_LT(rgb_error / f.rgb.data.size(), 4.0);  // mean error in 8-bit levels
    for (std::size_t k = 0; k < f.depth.depth_m.size(); ++k)
      ASSERT_NEAR(f.depth.depth_m[k], seen[i].depth.depth_m[k], 0.0005 + 1e-6) << k;
  }
  std::vector<const ReplayScan*> base;
  for (const auto& s : log.scans)
    if (!s.tilt) base.push_back(&s);
  ASSERT_EQ(base.size(), scans.size());
  for (std::size_t i = 0; i < scans.size(); ++i) {
    EXPECT_EQ(base[i]->scan.stamp_s, scans[i].stamp_s);
    ASSERT_EQ(base[i]->scan.ranges_m.size(), scans[i].ranges_m.size());
    for (std::size_t k = 0; k < scans[i].ranges_m.size(); ++k)
      ASSERT_NEAR(base[i]->scan.ranges_m[k], scans[i].ranges_m[k], 0.0005 + 1e-6);
  }
  // A damaged file is refused with its name.
  std::ofstream(path, std::ios::binary | std::ios::app) << "junk";
  EXPECT_THROW(ReadReplayLog(path), std::runtime_error);
  std::ofstream(::testing::TempDir() + "/not_a.replay") << "hello";
  EXPECT_THROW(ReadReplayLog(::testing::TempDir() + "/not_a.replay"), std::runtime_error);
}

TEST(ReplayTest, VideoAndViewerReplayAnEpisodeFromItsLog) {
  const std::string dir = Dir("video");
  std::ofstream(dir + "/small.yaml")
      << "name: small\nrobot: {camera: {width: 320, height: 240}}\nqueries: {count: 1}\n";
  const auto run = RunCli("run " + dir + "/small.yaml --seeds 0 --policies tsp --no-pictures" +
                          Models() + " --out " + dir + "/out");
  ASSERT_EQ(run.code, 0) << run.err;
  const std::string id = "small/tsp_seed0";
  const auto video = RunCli("video " + dir + "/out --episode " + id + " --out " + dir +
                            "/ep.mp4 --width 320 --height 240 --speed 4");
  ASSERT_EQ(video.code, 0) << video.err;
  EXPECT_GT(fs::file_size(dir + "/ep.mp4"), 10000u);
  EXPECT_NE(video.err.find(" frames at 10 fps"), std::string::npos) << video.err;
  EXPECT_NE(video.err.find("head camera inset: rendered"), std::string::npos) << video.err;
  // H.264 with its index first, and it decodes.
  {
    const std::string bytes = testing::Slurp(dir + "/ep.mp4");
    EXPECT_NE(bytes.find("avc1"), std::string::npos);
    EXPECT_LT(bytes.find("moov"), bytes.find("mdat"));
    cv::VideoCapture capture(dir + "/ep.mp4", cv::CAP_FFMPEG);
    ASSERT_TRUE(capture.isOpened());
    cv::Mat frame;
    ASSERT_TRUE(capture.read(frame));
    EXPECT_EQ(frame.cols, 320);
  }
  // The report replays the first episode into a video and embeds it in report.html.
  const auto report = RunCli("report " + dir + "/out --videos 1");
  ASSERT_EQ(report.code, 0) << report.err;
  EXPECT_TRUE(fs::exists(dir + "/out/episodes/" + id + ".mp4"));
  const std::string html = testing::Slurp(dir + "/out/report.html");
  EXPECT_NE(html.find("<video controls preload=\"metadata\" src=\"data:video/mp4;base64,"),
            std::string::npos);
  EXPECT_NE(RunCli("report " + dir + "/out --videos -1").code, 0);
  // With sensor frames in the log, the inset shows what the agent received.
  const auto logged = RunCli("run " + dir + "/small.yaml --seeds 0 --policies tsp --no-pictures" +
                             " --log-sensors" + Models() + " --out " + dir + "/logged");
  ASSERT_EQ(logged.code, 0) << logged.err;
  const auto recorded = RunCli("video " + dir + "/logged --episode " + id + " --out " + dir +
                               "/recorded.mp4 --width 320 --height 240 --speed 4");
  ASSERT_EQ(recorded.code, 0) << recorded.err;
  EXPECT_NE(recorded.err.find(" recorded frames)"), std::string::npos) << recorded.err;
  EXPECT_GT(fs::file_size(dir + "/recorded.mp4"), 10000u);
  const auto missing =
      RunCli("video " + dir + "/out --episode small/tsp_seed9 --out " + dir + "/x.mp4");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("no episode 'small/tsp_seed9'"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir + "/x.mp4"));
  // A clip: 2 s of sim time at 10 fps, closer in; a span outside the log is refused.
  const auto clip = RunCli("video " + dir + "/out --episode " + id + " --out " + dir +
                           "/clip.mp4 --width 320 --height 240 --from 3 --to 5 --distance 1.5");
  ASSERT_EQ(clip.code, 0) << clip.err;
  EXPECT_NE(clip.err.find("(21 frames at 10 fps, 2.0 s of sim time"), std::string::npos)
      << clip.err;
  const auto outside =
      RunCli("video " + dir + "/out --episode " + id + " --out " + dir + "/late.mp4 --from 100000");
  EXPECT_NE(outside.code, 0);
  EXPECT_NE(outside.err.find("expected a span inside the log's"), std::string::npos) << outside.err;
  EXPECT_FALSE(fs::exists(dir + "/late.mp4"));
  // The interactive viewer, on a virtual display, draws the episode at t = 10 s.
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "no xvfb-run";
  const std::string shot = dir + "/view.png";
  const std::string cmd = "xvfb-run -a -s '-screen 0 800x600x24' " + std::string(kViewer) + " " +
                          dir + "/out --episode " + id + " --seek 10 --width 640 --height 480 " +
                          "--screenshot " + shot + " >" + dir + "/view.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << testing::Slurp(dir + "/view.log");
  const cv::Mat img = cv::imread(shot);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 640);
  EXPECT_EQ(img.rows, 480);
  cv::Scalar mean, stddev;
  cv::meanStdDev(img, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 20.0) << "a blank window";
}

}  // namespace
}  // namespace seekbench::eval
