#pragma once
/// The `seekbench` verbs. Each returns the process exit code: 0 success, 1 runtime failure,
/// 2 bad input (the message names file, line and key).

#include <string>
#include <vector>

#include "eval/bench/bench.h"
#include "eval/store/result.h"
#include "scenarios/suite.h"

namespace seekbench::eval {

struct RunArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string seeds, policies, out_dir, models{"models/"};
  int workers{0};     // 0: the number of cores
  std::string shard;  // "i/N"
  bool rerun_failed{false};
  long long store_max_pages{0};
  bool json{false};
  bool no_pictures{false};
  bool log_sensors{false};     // RGB-D frames and laser scans in the replay logs
  bool unshared{false};        // every episode runs its own passive phase
  bool thread_at_fork{false};  // tests: SuiteOptions::thread_at_fork
};
/// The summary on stdout: one table (or JSON object) per suite; per variant for a sweep.
void PrintSuiteSummary(const scenarios::Suite& suite, const std::vector<ResultRow>& rows,
                       bool json);

/// `run` and `suite run`: a scenario file (a one-scenario suite) or a suite file.
int RunVerb(const RunArgs& a);

/// A results folder (what `run --out` wrote).
struct ResultsArgs {
  std::string dir;
  std::string code_version;   // report: which code version's rows (default: this build's)
  std::string format{"csv"};  // export: csv | jsonl
  std::string out;            // export: file (default stdout)
  int videos{0};              // report: render the first N episodes' videos and embed them
  bool json{false};
};
/// `report DIR`: report.md (and the summary) again from the store.
int ReportVerb(const ResultsArgs& a);
/// `export DIR`: every stored row as CSV or JSON Lines.
int ExportVerb(const ResultsArgs& a);

/// `compare A B`: two results folders of one suite, query by query (eval/stats/compare_stores.h).
struct CompareArgs {
  std::string a, b;
  bool json{false};
};
int CompareVerb(const CompareArgs& a);

struct RegressArgs {
  std::string dir;
  std::string baseline;
  std::string code_version;
  bool update{false};  // write the baseline from DIR (showing what changed)
  bool exact{false};   // any row difference fails (automatic when the code versions match)
  bool json{false};
};
/// `regress`: DIR against a baseline; exit 1 when a metric left its tolerance band.
int RegressVerb(const RegressArgs& a);

struct SlurmArgs {
  std::string suite;
  std::vector<std::string> overrides;
  std::string seeds, policies, out, models{"models/"};
  int array{1};
  int cpus_per_task{2};
  std::string partition, time;
  long long mem_mb{0};
  bool no_pictures{false};
  bool log_sensors{false};
};
/// `slurm`: writes <out>/slurm/array.sbatch (task i runs shard i/N) and merge.sbatch.
int SlurmVerb(const SlurmArgs& a);

struct MergeArgs {
  std::vector<std::string> inputs;  // results folders of one suite's shards
  std::string out;
  bool allow_mixed_versions{false};
  bool json{false};
};
/// `merge`: the shards' stores and episode files into one folder, then its report.
int MergeVerb(const MergeArgs& a);

struct VideoArgs {
  std::string dir, episode, out;
  double fps{10.0};
  double speed{1.0};  // sim seconds per video second
  double from_s{-1.0}, to_s{-1.0};  // the clip's sim-time span; negative: the log's ends
  double distance_m{4.5};            // the following camera's distance from the robot
  int width{960}, height{540};
  std::string backend;  // default: the scenario's
};
/// `video`: an episode replayed from its log, off-screen, to MP4.
int VideoVerb(const VideoArgs& a);

struct RenderArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  long long seed{0};
  std::string camera{"overview"};
  std::string out, video, policy{"tsp"}, models{"models/"};
  double seconds{10.0};
  double fps{10.0};
  int width{640}, height{480};
  std::string backend;  // default: the scenario's
};
int RenderVerb(const RenderArgs& a);

struct TrainArgs {
  std::string out{"models/"};
  int instances{10}, views{5};
  std::string categories;
  bool force{false};
  unsigned long long seed{12345};
  int width{640}, height{480};
  std::string backend{"osmesa"};
  /// Scenarios whose homes of `home_seeds` add views (no_homes: the catalog alone).
  std::vector<std::string> homes{"scenarios/thesis/ch9_policies.yaml",
                                 "scenarios/thesis/ch8_apartment.yaml",
                                 "scenarios/procedural/homes.yaml"};
  std::string home_seeds{"120..179"};
  int home_views{4};  // per table
  bool no_homes{false};
  bool json{false};
};
int TrainRecognizerVerb(const TrainArgs& a);

/// Whether an existing model file `out` is up to date when its provenance matches: always in a
/// git checkout (the provenance names the code version, the source's content hash, however
/// often the binary was relinked); outside one (version "unknown") only when `out` is newer
/// than this binary and every file of `inputs`. False when `out` does not exist.
bool ProvenanceDecides(const std::string& out, const std::vector<std::string>& inputs = {});

/// `train calibration`: the recognizer's per-cue temperatures (perception/calibration.h),
/// fitted on its recognitions of views in homes of training seeds.
struct CalibrateArgs {
  std::string models{"models/"};
  std::vector<std::string> scenarios{"scenarios/thesis/ch9_policies.yaml",
                                     "scenarios/thesis/ch8_apartment.yaml"};
  std::vector<std::string> overrides;  // applied to every scenario
  std::string seeds;                   // default: each scenario's training_seeds
  int views{4};                        // per table
  double precision{0.9};               // of verification's found decisions
  double miss_rate{0.05};              // of present targets' visits decided absent
  bool force{false};
  bool json{false};
};
int TrainCalibrationVerb(const CalibrateArgs& a);

/// `eval perception`: the pipeline against ground truth (perception_eval.h).
int EvalPerceptionVerb(const PerceptionArgs& a);

struct SceneArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  long long seed{0};
  std::string out;  // preview: output folder
  bool json{false};
};
/// `scene preview`: top-down map with labels, a rendered three-quarter view, scene.json, scene.xml.
int ScenePreviewVerb(const SceneArgs& a);
/// `scene stats`: counts by room type, category, container kind; misplaced objects.
int SceneStatsVerb(const SceneArgs& a);

struct CatalogArgs {
  std::string name;  // render: the category
  std::string out;
  int views{3};
  int instances{1};
  bool json{false};
  std::string arm{"all"};  // grasps: 4dof, 5dof, 7dof or all
  unsigned long long seed{7};
};
int CatalogListVerb(const CatalogArgs& a);
/// `catalog grasps`: each model's seeded instance alone on a table, grasps planned on its true
/// surface for each arm: how many base poses serve a grasp, or why none does.
int CatalogGraspsVerb(const CatalogArgs& a);
int CatalogRenderVerb(const CatalogArgs& a);
int CatalogSheetVerb(const CatalogArgs& a);

}  // namespace seekbench::eval
