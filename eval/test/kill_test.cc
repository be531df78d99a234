// The verbs that write, killed with SIGKILL at seeded random points: after each kill their output
// holds its old bytes or all the new ones, never a part, and a rerun gives the reference bytes.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <regex>
#include <sstream>
#include <thread>

#include "eval/test/cli_run.h"

namespace seekbench::eval {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using testing::Rows;
using testing::RunCli;
using testing::Slurp;

std::string Dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/kill_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<std::string> Words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream is(line);
  for (std::string w; is >> w;) words.push_back(w);
  return words;
}

// Runs `seekbench <args>` to its end; the seconds it took.
double TimedRun(const std::string& args) {
  const auto t0 = Clock::now();
  const auto r = RunCli(args);
  EXPECT_EQ(r.code, 0) << args << ":\n" << r.err;
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Starts `seekbench <args>` as a process group of its own (the verb and whatever it starts) and
// SIGKILLs the group `delay` later. False if it had already ended by then.
bool KilledMidway(const std::string& args, std::chrono::microseconds delay) {
  std::vector<std::string> words = Words(args);
  std::vector<char*> argv = {const_cast<char*>("seekbench")};
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execv(testing::kSeekbench, argv.data());
    _exit(127);
  }
  EXPECT_GT(pid, 0);
  setpgid(pid, pid);
  int status = 0;
  while (Clock::now() - start < delay) {
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(-pid, SIGKILL);
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status);
}

// Kills `seekbench <args>` at `kills` points drawn from a seeded generator over 5-85% of
// `seconds` (the time a whole run took), calling `before` ahead of each start and `after` once
// it is dead. The number of kills that came before the end.
int KillAtRandomPoints(const std::string& args, double seconds, unsigned seed, int kills,
                       const std::function<void()>& before, const std::function<void(int)>& after) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> at(0.05, 0.85);
  int midway = 0;
  for (int k = 0; k < kills; ++k) {
    before();
    const auto delay = std::chrono::microseconds(static_cast<long long>(at(rng) * seconds * 1e6));
    midway += KilledMidway(args, delay);
    after(k);
  }
  return midway;
}

// Files a writer leaves only while it writes: AtomicFile's temporaries, gnuplot's scripts.
std::vector<std::string> Leftovers(const std::string& dir) {
  std::vector<std::string> found;
  for (const auto& f : fs::recursive_directory_iterator(dir)) {
    const std::string name = f.path().filename().string();
    if (name.find(".tmp") != std::string::npos || f.path().extension() == ".gp")
      found.push_back(f.path().string());
  }
  return found;
}

TEST(KillTest, MergeAndReportKilledAtRandomPointsLeaveTheOldOutputOrTheWholeNewOne) {
  const std::string dir = Dir("merge");
  std::ofstream(dir + "/one.yaml")
      << "name: one\nrobot: {camera: {width: 320, height: 240}}\nqueries: {count: 1}\n";
  std::ofstream(dir + "/suite.yaml")
      << "suite: kill_suite\nscenarios: [one.yaml]\nseeds: 0..1\npolicies: [tsp]\n";
  const std::string models = std::string(" --models ") + testing::kModels;
  for (const char* shard : {"0", "1"}) {
    const auto r = RunCli("suite run " + dir + "/suite.yaml" + models + " --shard " + shard +
                          "/2 --no-pictures --out " + dir + "/s" + shard);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::string merge = "merge " + dir + "/s0 " + dir + "/s1 --out ";
  const double merge_s = TimedRun(merge + dir + "/ref");
  const std::string rows = Rows(dir + "/ref");
  const std::string md = Slurp(dir + "/ref/report.md"), html = Slurp(dir + "/ref/report.html");
  ASSERT_EQ(std::count(rows.begin(), rows.end(), '\n'), 2);
  ASSERT_FALSE(md.empty());

  // merge: no output folder, or the whole merged one.
  const std::string out = dir + "/merged";
  const int merges = KillAtRandomPoints(
      merge + out, merge_s, 1, 6, [] {},
      [&](int k) {
        if (!fs::exists(out)) return;
        EXPECT_EQ(Rows(out), rows) << "merge killed " << k;
        EXPECT_EQ(Slurp(out + "/report.md"), md) << "merge killed " << k;
        EXPECT_EQ(Slurp(out + "/report.html"), html) << "merge killed " << k;
      });
  EXPECT_GE(merges, 4) << "of 6 kills over " << merge_s << " s";
  ASSERT_EQ(RunCli(merge + out).code, 0);
  EXPECT_EQ(Rows(out), rows);
  EXPECT_EQ(Slurp(out + "/report.md"), md);
  EXPECT_FALSE(fs::exists(out + ".merging"));
  EXPECT_EQ(Leftovers(out), std::vector<std::string>{});

  // report: each file holds what it held before (here "old") or the whole new report.
  const std::string report = "report " + out;
  const double report_s = TimedRun(report);
  const int reports = KillAtRandomPoints(
      report, report_s, 2, 6,
      [&] {
        std::ofstream(out + "/report.md") << "old";
        std::ofstream(out + "/report.html") << "old";
      },
      [&](int k) {
        const std::string now_md = Slurp(out + "/report.md");
        EXPECT_TRUE(now_md == "old" || now_md == md) << "report killed " << k << ":\n" << now_md;
        const std::string now_html = Slurp(out + "/report.html");
        EXPECT_TRUE(now_html == "old" || now_html == html) << "report killed " << k;
      });
  EXPECT_GE(reports, 4) << "of 6 kills over " << report_s << " s";
  ASSERT_EQ(RunCli(report).code, 0);
  EXPECT_EQ(Slurp(out + "/report.md"), md);
  EXPECT_EQ(Slurp(out + "/report.html"), html);
  EXPECT_EQ(Leftovers(out), std::vector<std::string>{});
  EXPECT_EQ(Rows(out), rows);
}

TEST(KillTest, TrainAndConvertKilledAtRandomPointsLeaveTheOldFileOrTheWholeNewOne) {
  const std::string dir = Dir("train");
  struct Writer {
    std::string name, args, out;
  };
  const std::string vectors = SEEKBENCH_WORD_VECTORS_JSON;  // the npm package's
  const std::vector<Writer> writers = {
      {"train",
       "train recognizer --instances 2 --views 2 --width 160 --height 120 "
       "--categories mug,bowl,book --no-homes --force --out ",
       dir + "/models/recognizer.yml.gz"},
      {"convert",
       "semantics convert --from " + vectors + " --vocabulary " + testing::kSourceDir +
           "/perception/test/data/vocabulary.txt --catalog-words --force --out ",
       dir + "/models/word_vectors.sbwv"},
  };
  fs::create_directories(dir + "/models");
  unsigned seed = 3;
  for (const Writer& w : writers) {
    const std::string ref = dir + "/ref_" + fs::path(w.out).filename().string();
    const double seconds = TimedRun(w.args + ref);
    const std::string bytes = Slurp(ref);
    ASSERT_GT(bytes.size(), 1000u) << w.name;
    const int midway = KillAtRandomPoints(
        w.args + w.out, seconds, seed++, 5, [&] { std::ofstream(w.out) << "old"; },
        [&](int k) {
          const std::string now = Slurp(w.out);
          EXPECT_TRUE(now == "old" || now == bytes)
              << w.name << " killed " << k << ": " << now.size() << " bytes";
        });
    EXPECT_GE(midway, 4) << w.name << ": of 5 kills over " << seconds << " s";
    ASSERT_EQ(RunCli(w.args + w.out).code, 0) << w.name;
    EXPECT_EQ(Slurp(w.out), bytes) << w.name << ": the rerun differs from the reference";
  }
  EXPECT_EQ(Leftovers(dir + "/models"), std::vector<std::string>{});
}

}  // namespace
}  // namespace seekbench::eval
