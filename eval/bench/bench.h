#pragma once
/// The `seekbench bench` verbs: the harness and the stack against bare baselines run side by
/// side (a bare MuJoCo loop, a plain PCL chain, bare OMPL). Each prints its figures, writes
/// them as JSON with --json-out, and returns the process exit code (cli/verbs.h).

#include <functional>
#include <string>
#include <vector>

namespace seekbench::eval {

/// The perception verbs' arguments (`eval perception` and `bench perception`).
struct PerceptionArgs {
  std::string scenario{"scenarios/thesis/ch8_apartment.yaml"};
  std::vector<std::string> overrides;
  std::string seeds{"0..2"};
  int views{4};  // per table
  double near_m{1.5};
  std::string models{"models/"};
  std::string out;
  bool no_attention{false};
  bool json{false};
  std::string json_out;
};
/// `bench perception`: the plain PCL chain vs the pipeline on the same rendered frames.
int BenchPerceptionVerb(const PerceptionArgs& a);

struct BenchSimArgs {
  std::string scenario{"scenarios/thesis/ch9_policies.yaml"};
  std::string models{"models/"};
  long long seed{0};
  int steps{20000};
  int frames{60};
  bool episode{true};
  bool json{false};
  std::string json_out;
};
int BenchSimVerb(const BenchSimArgs& a);

struct BenchScenesArgs {
  int rooms{7};
  int objects{100};
  int steps{5000};
  long long seed{0};
  double sleep_radius_m{0.35};
  bool json{false};
  std::string json_out;
};
/// `bench scenes`: generation and compile time of a home, and physics with vs without objects.
int BenchScenesVerb(const BenchScenesArgs& a);

struct BenchSuiteArgs {
  std::string scenario{"scenarios/thesis/ch9_policies.yaml"};
  std::string seeds{"0..99"};
  std::string scaling_seeds{"0..1"};
  std::string policies{"random,tsp,plsa"};
  std::string models{"models/"};
  std::string out;  // default out/bench_suite
  int workers{0};   // default: the cores
  bool skip_full{false};
  bool json{false};
  std::string json_out;
};
/// `bench suite`: suite wall time, 1 vs N worker throughput, harness overhead vs a bare loop.
int BenchSuiteVerb(const BenchSuiteArgs& a);

struct BenchPlannerArgs {
  std::string scenario{"scenarios/thesis/ch8_apartment.yaml"};
  std::string seeds{"0..2"};
  int pairs{30};
  double min_distance_m{3.0};
  double ompl_time_s{1.0};
  bool json{false};
  std::string json_out;
};
/// `bench planner`: the grid A* against OMPL on the same grids and pairs.
int BenchPlannerVerb(const BenchPlannerArgs& a);

struct BenchCompletionArgs {
  int instances{2};
  int views{3};
  std::string categories;  // comma-separated; empty: the whole catalog
  unsigned long long seed{2024};
  int width{640}, height{480};
  std::string sheet;  // a PNG of each category's first completion, if named
  bool json{false};
  std::string json_out;
};
/// `bench completion`: shape completion against the catalog's true surfaces: error (mm),
/// coverage and ms per object, per category and for round objects 10-20 cm across.
int BenchCompletionVerb(const BenchCompletionArgs& a);

struct BenchArmArgs {
  std::string arm{"4dof"};
  int scenes{30};
  unsigned long long seed{2024};
  int clutter{6};
  std::string planner{"RRTConnect"};
  long long max_checks{40000};
  int width{640}, height{480};
  bool json{false};
  std::string json_out;
};
/// `bench arm`: the planned approach to a grasp (OMPL + FCL on what the camera saw) against
/// straight joint interpolation on staged cluttered tabletops: planning success, ms, path
/// length and the simulator's arm contacts per approach.
int BenchArmVerb(const BenchArmArgs& a);

/// The seeds of a range "A..B" given as option `key`. @throws ConfigError.
std::vector<long long> SeedList(const std::string& text, const std::string& key = "--seeds");
/// The non-empty items of a comma-separated option ("mug,,book": mug, book).
std::vector<std::string> CommaList(const std::string& text);
/// A progress callback (done, total): on a terminal one line rewritten with the ETA, else one
/// line per call.
std::function<void(int, int)> Progress(const std::string& what);
/// `v` fixed to `digits` decimals for text output; "null" when not finite.
std::string Num(double v, int digits = 3);

}  // namespace seekbench::eval
