// The seekbench command line.

#include <CLI/CLI.hpp>
#include <iostream>

#include "core/code_version.h"
#include "core/error.h"
#include "eval/cli/verb_semantics.h"
#include "eval/cli/verbs.h"
#include "eval/run/suite_runner.h"
#include "planning/arm_planner.h"
#include "scenarios/scenario.h"

namespace {
// The arms' names (robot.arm) for an option's check, and `extra` after them.
std::vector<std::string> ArmNames(std::vector<std::string> extra = {}) {
  std::vector<std::string> names;
  for (const auto& [name, kind] : seekbench::scenarios::ArmKindNames()) names.push_back(name);
  names.insert(names.end(), extra.begin(), extra.end());
  return names;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace seekbench::eval;
  CLI::App app{
      "seekbench: a physics-simulation test bench for household robots that search for, "
      "grasp and deliver objects"};
  app.set_version_flag("--version", std::string("seekbench ") + seekbench::CodeVersion() +
                                        " (commit " + seekbench::CodeCommit() + ")");
  app.require_subcommand(1);

  RunArgs run;
  // `run` and `suite run` take the same options.
  const auto add_run_options = [&run](CLI::App* cmd, const char* what) {
    cmd->add_option("scenario", run.scenario, what)->required()->check(CLI::ExistingFile);
    cmd->add_option("overrides", run.overrides,
                    "Scenario overrides key=value (e.g. queries.count=3), for every scenario");
    cmd->add_option("--seeds", run.seeds, "Seed range, e.g. 0..9 (overrides the files' seeds)");
    cmd->add_option("--policies", run.policies,
                    "Comma-separated policies: random, tsp, frontier, plsa, plsa_direct, "
                    "expected_time, ground_truth");
    cmd->add_option("--out", run.out_dir, "Output folder (default out/<suite name>)");
    cmd->add_option("--models", run.models,
                    "Models folder (or recognizer file): recognizer.yml.gz from `seekbench train "
                    "recognizer`, word_vectors.sbwv from `seekbench semantics convert`")
        ->capture_default_str();
    cmd->add_option("--workers", run.workers,
                    "Episodes run at once, one process each (default: the number of cores)")
        ->check(CLI::Range(1, 256));
    cmd->add_option("--shard", run.shard,
                    "Run only shard i of N (i/N, 0 <= i < N): every N-th episode of the suite, "
                    "from the i-th; merge the shards' folders with `seekbench merge`");
    cmd->add_flag("--rerun-failed", run.rerun_failed,
                  "Run again the stored episodes that failed to run (crash, signal, timeout, "
                  "memory limit, error); finished ones stay");
    cmd->add_option("--store-max-pages", run.store_max_pages,
                    "Cap the result store at this many SQLite pages (simulates a full disk)")
        ->group("");
    cmd->add_flag("--json", run.json,
                  "Print the summary as one JSON object on stdout (logs go to stderr)");
    cmd->add_flag("--no-pictures", run.no_pictures, "Skip the per-episode top-down pictures");
    cmd->add_flag("--log-sensors", run.log_sensors,
                  "Also keep every RGB-D frame (JPEG RGB, millimetre PNG depth) and laser scan "
                  "the agent received in the episodes' replay logs (`video` then shows the "
                  "recorded head camera)");
    cmd->add_flag("--no-shared-passive", run.unshared,
                  "Run every episode's passive phase in its own process; by default it runs once "
                  "per seed for all policies, with the same rows");
    cmd->add_flag("--test-thread-at-fork", run.thread_at_fork,
                  "Leave a thread running where a seed's process would fork (tests the way "
                  "around it)")
        ->group("");
  };
  auto* run_cmd = app.add_subcommand(
      "run",
      "Run a scenario's (or a suite's) episodes (seeds x policies) headless, store the results, "
      "write the report and print a summary per policy");
  add_run_options(run_cmd, "Scenario YAML file (or a suite file)");
  auto* suite_cmd = app.add_subcommand("suite", "Suites: scenarios x seeds x policies x sweeps");
  suite_cmd->require_subcommand(1);
  auto* suite_run_cmd = suite_cmd->add_subcommand(
      "run",
      "Run a suite's episodes, one process each, N at a time; resume what is stored; write "
      "the report");
  add_run_options(suite_run_cmd, "Suite YAML file (or a scenario file: a one-scenario suite)");

  ResultsArgs results;
  auto* report_cmd = app.add_subcommand(
      "report", "Write report.md again from a results folder's store (and print the summary)");
  report_cmd->add_option("dir", results.dir, "Results folder (run --out)")
      ->required()
      ->check(CLI::ExistingDirectory);
  report_cmd->add_option("--code-version", results.code_version,
                         "Report this code version's rows (default: this build's, else the "
                         "newest stored)");
  report_cmd->add_flag("--json", results.json, "Print the summary as one JSON object");
  report_cmd
      ->add_option("--videos", results.videos,
                   "Replay the first N episodes into videos (episodes/<id>.mp4, 640x360, 4x) "
                   "and embed them in report.html")
      ->check(CLI::Range(0, 100000));
  auto* export_cmd =
      app.add_subcommand("export", "Every stored result row as CSV or JSON Lines, all columns");
  export_cmd->add_option("dir", results.dir, "Results folder (run --out)")
      ->required()
      ->check(CLI::ExistingDirectory);
  export_cmd->add_option("--format", results.format, "csv or jsonl")
      ->check(CLI::IsMember({"csv", "jsonl"}))
      ->capture_default_str();
  export_cmd->add_option("--out", results.out, "Write to this file (default: stdout)");
  CompareArgs compare;
  auto* compare_cmd = app.add_subcommand(
      "compare",
      "Two results folders of one suite, query by query: each policy's success paired on the "
      "queries both ran (difference with its interval and p-value, queries gained and lost, "
      "failure reasons side by side)");
  compare_cmd->add_option("a", compare.a, "Results folder (the reference, e.g. main)")
      ->required()
      ->check(CLI::ExistingDirectory);
  compare_cmd->add_option("b", compare.b, "Results folder (the change)")
      ->required()
      ->check(CLI::ExistingDirectory);
  compare_cmd->add_flag("--json", compare.json, "Print the comparison as one JSON object");
  RegressArgs regress;
  auto* regress_cmd = app.add_subcommand(
      "regress",
      "Compare a results folder with a baseline: identical rows pass; otherwise every metric "
      "must stay within its tolerance band (exact when the code version is the baseline's)");
  regress_cmd->add_option("dir", regress.dir, "Results folder (run --out)")
      ->required()
      ->check(CLI::ExistingDirectory);
  regress_cmd
      ->add_option("--baseline", regress.baseline, "Baseline file, e.g. baselines/smoke.json")
      ->required();
  regress_cmd->add_flag("--update", regress.update,
                        "Write the baseline from DIR and show what changed against the old one");
  regress_cmd->add_flag("--exact", regress.exact,
                        "Fail on any changed row, whatever the code version");
  regress_cmd->add_option("--code-version", regress.code_version,
                          "Compare this code version's rows (default: this build's, else the "
                          "newest stored)");
  regress_cmd->add_flag("--json", regress.json, "Print the comparison as one JSON object");
  SlurmArgs slurm;
  auto* slurm_cmd = app.add_subcommand(
      "slurm",
      "Write an sbatch job array (task i runs shard i/N of the suite, resuming from its store "
      "when requeued) and a merge job; prints the line that submits both");
  slurm_cmd->add_option("suite", slurm.suite, "Suite (or scenario) YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  slurm_cmd->add_option("overrides", slurm.overrides, "Scenario overrides key=value");
  slurm_cmd->add_option("--array", slurm.array, "Array tasks (shards)")
      ->required()
      ->check(CLI::Range(1, 100000));
  slurm_cmd->add_option("--partition", slurm.partition, "Slurm partition");
  slurm_cmd->add_option("--time", slurm.time, "Time limit per task (Slurm format, e.g. 2:00:00)");
  slurm_cmd->add_option("--cpus-per-task", slurm.cpus_per_task, "Cores per task (its workers)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  slurm_cmd->add_option("--mem", slurm.mem_mb, "Memory per task (MiB)");
  slurm_cmd->add_option("--seeds", slurm.seeds, "Seed range (overrides the files')");
  slurm_cmd->add_option("--policies", slurm.policies, "Comma-separated policies");
  slurm_cmd->add_option("--out", slurm.out, "Results folder (default out/<suite name>)");
  slurm_cmd->add_option("--models", slurm.models, "Models folder (or recognizer file)")
      ->capture_default_str();
  slurm_cmd->add_flag("--no-pictures", slurm.no_pictures, "Skip per-episode pictures");
  slurm_cmd->add_flag("--log-sensors", slurm.log_sensors,
                      "Sensor frames in the replay logs (as run --log-sensors)");
  MergeArgs merge;
  auto* merge_cmd = app.add_subcommand(
      "merge",
      "Combine the results folders of one suite's shards (run --shard i/N) into one, then "
      "write its report; refuses rows of different code versions unless told");
  merge_cmd->add_option("inputs", merge.inputs, "Shard results folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge_cmd->add_option("--out", merge.out, "The merged folder")->required();
  merge_cmd->add_flag("--allow-mixed-versions", merge.allow_mixed_versions,
                      "Merge rows of different code versions (they stay keyed apart)");
  merge_cmd->add_flag("--json", merge.json, "Print the merged summary as one JSON object");

  VideoArgs video;
  auto* video_cmd = app.add_subcommand(
      "video",
      "Replay an episode from its log (no stack re-run) into an MP4: a camera following the "
      "robot, the head camera as an inset, query / policy / action / sim time overlaid");
  video_cmd->add_option("dir", video.dir, "Results folder (run --out)")
      ->required()
      ->check(CLI::ExistingDirectory);
  video_cmd
      ->add_option("--episode", video.episode,
                   "Episode id, <variant>/<policy>_seed<N> (see report.md)")
      ->required();
  video_cmd->add_option("--out", video.out, "MP4 file")->required();
  video_cmd->add_option("--fps", video.fps, "Frames per second")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 120.0));
  video_cmd->add_option("--speed", video.speed, "Sim seconds per video second")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 100.0));
  video_cmd
      ->add_option("--from", video.from_s, "Start at this sim time (s; default: the log's start)")
      ->check(CLI::NonNegativeNumber);
  video_cmd->add_option("--to", video.to_s, "End at this sim time (s; default: the log's end)")
      ->check(CLI::NonNegativeNumber);
  video_cmd
      ->add_option("--distance", video.distance_m, "Following camera's distance from the robot (m)")
      ->check(CLI::Range(0.5, 50.0));
  video_cmd->add_option("--width", video.width, "Width")
      ->capture_default_str()
      ->check(CLI::Range(64, 4096));
  video_cmd->add_option("--height", video.height, "Height")
      ->capture_default_str()
      ->check(CLI::Range(48, 4096));
  video_cmd->add_option("--backend", video.backend, "osmesa or egl (default: the scenario's)")
      ->check(CLI::IsMember({"osmesa", "egl"}));

  RenderArgs render;
  auto* render_cmd = app.add_subcommand("render",
                                        "Render a scene off-screen (OSMesa or EGL, no display): a "
                                        "still with --out, a video of an episode with --video");
  render_cmd->add_option("scenario", render.scenario, "Scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  render_cmd->add_option("overrides", render.overrides, "Scenario overrides key=value");
  render_cmd->add_option("--seed", render.seed, "Episode seed (sets the scene)")
      ->capture_default_str();
  render_cmd
      ->add_option("--camera", render.camera,
                   "overview (fixed, top-down) or head (the robot's RGB-D)")
      ->check(CLI::IsMember({"overview", "head"}))
      ->capture_default_str();
  render_cmd->add_option("--out", render.out, "Write a still PNG of the settled scene");
  render_cmd->add_option("--video", render.video, "Write an MP4 of the robot running an episode");
  render_cmd->add_option("--seconds", render.seconds, "Video length in sim seconds")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  render_cmd->add_option("--fps", render.fps, "Video frame rate")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  render_cmd->add_option("--policy", render.policy, "Policy the robot runs in the video")
      ->capture_default_str();
  render_cmd->add_option("--models", render.models, "Recognizer (for --video)")
      ->capture_default_str();
  render_cmd->add_option("--width", render.width, "Image width")
      ->capture_default_str()
      ->check(CLI::Range(16, 4096));
  render_cmd->add_option("--height", render.height, "Image height")
      ->capture_default_str()
      ->check(CLI::Range(16, 4096));
  render_cmd
      ->add_option("--backend", render.backend,
                   "osmesa or egl (default: the scenario's sim.render_backend)")
      ->check(CLI::IsMember({"osmesa", "egl"}));

  auto* train_cmd =
      app.add_subcommand("train", "Build the robot's recognition data offline from rendered views");
  train_cmd->require_subcommand(1);
  TrainArgs train;
  auto* train_recognizer = train_cmd->add_subcommand(
      "recognizer",
      "The recognizer (VFH database + appearance forest) from the agent's own attention and "
      "segmentation on seeded renders of every catalog category and of homes of training "
      "seeds; skipped when the file was trained with the same parameters and code");
  train_recognizer->add_option("--out", train.out, "Output folder (or .yml.gz file)")
      ->capture_default_str();
  train_recognizer->add_option("--instances", train.instances, "Instances per category")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  train_recognizer->add_option("--views", train.views, "Views per instance")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  train_recognizer->add_option("--seed", train.seed, "Training seed")->capture_default_str();
  train_recognizer->add_option("--width", train.width, "Camera width")
      ->capture_default_str()
      ->check(CLI::Range(64, 4096));
  train_recognizer->add_option("--height", train.height, "Camera height")
      ->capture_default_str()
      ->check(CLI::Range(48, 4096));
  train_recognizer->add_option("--backend", train.backend, "osmesa or egl")
      ->check(CLI::IsMember({"osmesa", "egl"}))
      ->capture_default_str();
  train_recognizer->add_option("--categories", train.categories,
                               "Comma-separated catalog categories (default: all)");
  train_recognizer
      ->add_option("--home", train.homes,
                   "Scenario whose homes add views of their objects among neighbours "
                   "(repeatable), rendered at --width x --height")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  train_recognizer
      ->add_option("--home-seeds", train.home_seeds,
                   "Seed range of those homes, 100 and up, apart from the calibration's")
      ->capture_default_str();
  train_recognizer->add_option("--home-views", train.home_views, "Views per table of a home")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  train_recognizer->add_flag("--no-homes", train.no_homes, "Train on the catalog's views alone");
  train_recognizer->add_flag("--force", train.force, "Train even if the file is up to date");
  train_recognizer->add_flag("--json", train.json, "Print what was written as JSON");
  CalibrateArgs calibrate;
  auto* train_calibration = train_cmd->add_subcommand(
      "calibration",
      "The recognizer's posterior calibration (one temperature per cue, maximum likelihood) and "
      "the query-aware verification's accept and reject thresholds (for --precision), on its "
      "recognitions of views around every table of training-seed homes; written beside the "
      "recognizer and required by every verb that loads it; skipped when up to date");
  train_calibration->add_option("--models", calibrate.models, "Models folder (or recognizer file)")
      ->capture_default_str();
  train_calibration
      ->add_option("--scenario", calibrate.scenarios,
                   "Scenario whose homes are viewed (repeatable)")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  train_calibration->add_option("overrides", calibrate.overrides,
                                "Scenario overrides key=value, for every scenario");
  train_calibration->add_option("--seeds", calibrate.seeds,
                                "Seed range, 100 and up (default: each scenario's training_seeds)");
  train_calibration->add_option("--views", calibrate.views, "Views per table")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  train_calibration
      ->add_option("--precision", calibrate.precision,
                   "Precision the verification thresholds are fitted for (found decisions that "
                   "are the right object)")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 0.9999));
  train_calibration
      ->add_option("--miss-rate", calibrate.miss_rate,
                   "Share of the visits of a table holding the target that verification may "
                   "decide absent")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.5));
  train_calibration->add_flag("--force", calibrate.force, "Fit even if the file is up to date");
  train_calibration->add_flag("--json", calibrate.json, "Print the fit as JSON");

  auto* eval_cmd = app.add_subcommand("eval", "Measure parts of the stack against ground truth");
  eval_cmd->require_subcommand(1);
  PerceptionArgs perc;
  auto* eval_perception = eval_cmd->add_subcommand(
      "perception",
      "Table detection, tabletop segmentation, recognition (top-1/top-3 on instances new to the "
      "recognizer, confusion matrix) and position error on rendered views around every table");
  eval_perception->add_option("scenario", perc.scenario, "Scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  eval_perception->add_option("overrides", perc.overrides, "Scenario overrides key=value");
  eval_perception->add_option("--seeds", perc.seeds, "Seed range, e.g. 0..4")
      ->capture_default_str();
  eval_perception->add_option("--views", perc.views, "Views per table")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  eval_perception->add_option("--near", perc.near_m, "Targets hold for views this close (m)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  eval_perception->add_option("--models", perc.models, "Recognizer (folder or file)")
      ->capture_default_str();
  eval_perception->add_option("--out", perc.out,
                              "Folder for confusion.png (default out/perception_<scenario>)");
  eval_perception->add_flag("--no-attention", perc.no_attention,
                            "Segment the whole frame instead of the attended table region");
  eval_perception->add_flag("--json", perc.json, "Print the figures as one JSON object");
  eval_perception->add_option("--json-out", perc.json_out, "Also write the JSON to this file");

  auto* bench_cmd =
      app.add_subcommand("bench", "Benchmarks: the harness against bare baselines, side by side");
  bench_cmd->require_subcommand(1);
  BenchSimArgs bench;
  bool no_episode = false;
  auto* bench_sim = bench_cmd->add_subcommand(
      "sim",
      "Physics steps/s vs a bare mj_step loop (and mujoco-testspeed), rendered RGB-D frames/s vs a "
      "bare "
      "mjr_render+mjr_readPixels loop, and a full episode's real-time factor");
  bench_sim->add_option("--scenario", bench.scenario, "Scenario whose scene is measured")
      ->capture_default_str();
  bench_sim->add_option("--models", bench.models, "Recognizer (for the episode)")
      ->capture_default_str();
  bench_sim->add_option("--seed", bench.seed, "Scene seed")->capture_default_str();
  bench_sim->add_option("--steps", bench.steps, "Physics steps per measurement")
      ->capture_default_str();
  bench_sim->add_option("--frames", bench.frames, "Frames per rendering measurement")
      ->capture_default_str();
  bench_sim->add_flag("--no-episode", no_episode, "Skip the full-episode measurement");
  bench_sim->add_flag("--json", bench.json, "Print the figures as one JSON object on stdout");
  bench_sim->add_option("--json-out", bench.json_out, "Also write the JSON figures to this file");

  PerceptionArgs bench_perc;
  bench_perc.seeds = "0";
  bench_perc.views = 3;
  auto* bench_perception = bench_cmd->add_subcommand(
      "perception",
      "The plain PCL tutorial chain on the full frame vs the pipeline with cognitive attention, "
      "on the same rendered frames: ms per frame, ratio, segmentation recall");
  bench_perception->add_option("--scenario", bench_perc.scenario, "Scenario YAML file")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  bench_perception->add_option("--seeds", bench_perc.seeds, "Seed range")->capture_default_str();
  bench_perception->add_option("--views", bench_perc.views, "Views per table")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  bench_perception->add_option("--near", bench_perc.near_m, "Views at most this far (m)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  bench_perception->add_option("--models", bench_perc.models, "Recognizer (folder or file)")
      ->capture_default_str();
  bench_perception->add_flag("--json", bench_perc.json, "Print the figures as one JSON object");
  bench_perception->add_option("--json-out", bench_perc.json_out,
                               "Also write the JSON to this file");

  BenchCompletionArgs bench_co;
  auto* bench_completion = bench_cmd->add_subcommand(
      "completion",
      "Shape completion against the catalog's true surfaces: seeded single-object views of "
      "every model, error (mm), coverage and ms per object, per category");
  bench_completion->add_option("--instances", bench_co.instances, "Instances per category")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  bench_completion->add_option("--views", bench_co.views, "Views per instance")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  bench_completion->add_option("--categories", bench_co.categories,
                               "Comma-separated catalog models (default: all)");
  bench_completion->add_option("--seed", bench_co.seed, "Seed")->capture_default_str();
  bench_completion->add_option("--width", bench_co.width, "Camera width")
      ->capture_default_str()
      ->check(CLI::Range(32, 4096));
  bench_completion->add_option("--height", bench_co.height, "Camera height")
      ->capture_default_str()
      ->check(CLI::Range(32, 4096));
  bench_completion->add_option("--sheet", bench_co.sheet,
                               "Write a PNG of each category's first completion, from above and "
                               "from the side");
  bench_completion->add_flag("--json", bench_co.json,
                             "Print the figures as one JSON object on stdout");
  bench_completion->add_option("--json-out", bench_co.json_out,
                               "Also write the JSON figures to this file");

  BenchArmArgs bench_arm_args;
  auto* bench_arm = bench_cmd->add_subcommand(
      "arm",
      "The arm's approach to a grasp planned around what the camera saw (OMPL + FCL) against "
      "straight joint interpolation, on staged cluttered tabletops: success, ms, path length, "
      "the simulator's arm contacts");
  bench_arm->add_option("--arm", bench_arm_args.arm, "The robot's arm")
      ->capture_default_str()
      ->check(CLI::IsMember(ArmNames()));
  bench_arm->add_option("--scenes", bench_arm_args.scenes, "Staged tabletops")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  bench_arm->add_option("--seed", bench_arm_args.seed, "Seed")->capture_default_str();
  bench_arm->add_option("--clutter", bench_arm_args.clutter, "Objects besides the target")
      ->capture_default_str()
      ->check(CLI::Range(0, 30));
  bench_arm->add_option("--planner", bench_arm_args.planner, "OMPL planner")
      ->capture_default_str()
      ->check(CLI::IsMember(seekbench::planning::ArmPlannerNames()));
  bench_arm
      ->add_option("--max-checks", bench_arm_args.max_checks,
                   "Planning budget in configuration checks")
      ->capture_default_str()
      ->check(CLI::Range(1LL, 100000000LL));
  bench_arm->add_option("--width", bench_arm_args.width, "Camera width")
      ->capture_default_str()
      ->check(CLI::Range(32, 4096));
  bench_arm->add_option("--height", bench_arm_args.height, "Camera height")
      ->capture_default_str()
      ->check(CLI::Range(32, 4096));
  bench_arm->add_flag("--json", bench_arm_args.json,
                      "Print the figures as one JSON object on stdout");
  bench_arm->add_option("--json-out", bench_arm_args.json_out,
                        "Also write the JSON figures to this file");

  auto* bench_scenes =
      bench_cmd->add_subcommand("scenes",
                                "Generate + compile time of a procedural home, and physics steps/s "
                                "with its resting objects vs the "
                                "same home without them");
  BenchScenesArgs bench_sc;
  bench_scenes->add_option("--rooms", bench_sc.rooms, "Rooms")
      ->capture_default_str()
      ->check(CLI::Range(1, 12));
  bench_scenes->add_option("--objects", bench_sc.objects, "Objects aimed for (as many as fit)")
      ->capture_default_str();
  bench_scenes->add_option("--steps", bench_sc.steps, "Physics steps per measurement")
      ->capture_default_str();
  bench_scenes->add_option("--seed", bench_sc.seed, "Home seed")->capture_default_str();
  bench_scenes
      ->add_option("--sleep-radius", bench_sc.sleep_radius_m,
                   "Objects farther than this from the robot sleep")
      ->capture_default_str();
  bench_scenes->add_flag("--json", bench_sc.json, "Print the figures as one JSON object on stdout");
  bench_scenes->add_option("--json-out", bench_sc.json_out,
                           "Also write the JSON figures to this file");

  auto* bench_planner = bench_cmd->add_subcommand(
      "planner",
      "Grid A* (the agent's) vs OMPL RRT-Connect in SE(2) on the same occupancy grids and "
      "seeded pairs of free poses: success, median ms per plan, path length");
  BenchPlannerArgs bench_pl;
  bench_planner->add_option("--scenario", bench_pl.scenario, "Scenario whose homes are used")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  bench_planner->add_option("--seeds", bench_pl.seeds, "Home seeds, e.g. 0..2")
      ->capture_default_str();
  bench_planner->add_option("--pairs", bench_pl.pairs, "Start/goal pairs per home")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  bench_planner->add_option("--ompl-time", bench_pl.ompl_time_s, "OMPL's planning time limit (s)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  bench_planner->add_flag("--json", bench_pl.json, "Print the figures as one JSON object");
  bench_planner->add_option("--json-out", bench_pl.json_out, "Also write the JSON to this file");

  BenchSuiteArgs bench_su;
  auto* bench_suite = bench_cmd->add_subcommand(
      "suite",
      "The ch. 9 suite at scale (default 100 seeds x random, tsp, plsa x 5 queries) with N "
      "workers; throughput with 1 vs N workers and the harness's overhead against a bare "
      "in-process loop of the same episodes");
  bench_suite->add_option("--scenario", bench_su.scenario, "Scenario (or suite) file")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  bench_suite->add_option("--seeds", bench_su.seeds, "Seeds of the full run")
      ->capture_default_str();
  bench_suite
      ->add_option("--scaling-seeds", bench_su.scaling_seeds,
                   "Seeds of the bare / 1-worker / N-worker comparison")
      ->capture_default_str();
  bench_suite->add_option("--policies", bench_su.policies, "Policies")->capture_default_str();
  bench_suite->add_option("--models", bench_su.models, "Models folder")->capture_default_str();
  bench_suite->add_option("--out", bench_su.out, "Results folder (default out/bench_suite)");
  bench_suite->add_option("--workers", bench_su.workers, "Workers (default: the cores)")
      ->check(CLI::Range(1, 256));
  bench_suite->add_flag("--skip-full", bench_su.skip_full, "Only the scaling comparison");
  bench_suite->add_flag("--json", bench_su.json, "Print the figures as one JSON object");
  bench_suite->add_option("--json-out", bench_su.json_out, "Also write the JSON to this file");

  auto* scene_cmd = app.add_subcommand("scene", "Look at the homes a scenario generates");
  scene_cmd->require_subcommand(1);
  SceneArgs scene;
  auto* preview = scene_cmd->add_subcommand(
      "preview",
      "Write a labelled top-down map, a rendered three-quarter view, scene.json and scene.xml");
  preview->add_option("scenario", scene.scenario, "Scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  preview->add_option("overrides", scene.overrides, "Scenario overrides key=value");
  preview->add_option("--seed", scene.seed, "Seed")->capture_default_str();
  preview->add_option("--out", scene.out, "Output folder")->required();
  auto* stats = scene_cmd->add_subcommand(
      "stats", "Counts by room type, container, object group and category");
  stats->add_option("scenario", scene.scenario, "Scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  stats->add_option("overrides", scene.overrides, "Scenario overrides key=value");
  stats->add_option("--seed", scene.seed, "Seed")->capture_default_str();
  stats->add_flag("--json", scene.json, "Print the counts as one JSON object");

  auto* catalog_cmd = app.add_subcommand("catalog", "The household object catalog");
  catalog_cmd->require_subcommand(1);
  CatalogArgs catalog;
  auto* catalog_list =
      catalog_cmd->add_subcommand("list", "Every object model: group, shape, size, mass, synonyms");
  catalog_list->add_flag("--json", catalog.json, "Print the catalog as JSON");
  auto* catalog_render =
      catalog_cmd->add_subcommand("render", "Render a few views of one object model");
  catalog_render->add_option("name", catalog.name, "Category name (see catalog list)")->required();
  catalog_render->add_option("--out", catalog.out, "Output folder")->required();
  catalog_render->add_option("--views", catalog.views, "Views per instance")
      ->capture_default_str()
      ->check(CLI::Range(1, 36));
  catalog_render->add_option("--instances", catalog.instances, "Seeded instances")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  auto* catalog_grasps = catalog_cmd->add_subcommand(
      "grasps",
      "Whether each model can be grasped, per arm: a seeded instance alone on a table, grasps "
      "planned on its true surface (no camera)");
  catalog_grasps->add_option("--arm", catalog.arm, "4dof, 5dof, 7dof or all")
      ->capture_default_str()
      ->check(CLI::IsMember(ArmNames({"all"})));
  catalog_grasps->add_option("--seed", catalog.seed, "Seed of the instances")
      ->capture_default_str();
  catalog_grasps->add_flag("--json", catalog.json, "Print the table as one JSON object");
  auto* catalog_sheet = catalog_cmd->add_subcommand(
      "sheet", "A contact sheet (PNG) of every model, one close-up per instance");
  catalog_sheet->add_option("--out", catalog.out, "Output PNG file")->required();
  catalog_sheet->add_option("--instances", catalog.instances, "Seeded instances per model")
      ->capture_default_str()
      ->check(CLI::Range(1, 10));

  const SemanticsCli semantics = AddSemanticsCli(&app);

  // A usage error exits 2, as bad input in a file does; a verb that does not exist says so.
  std::string verbs;
  bool known = argc < 2 || argv[1][0] == '-';
  for (const CLI::App* sub : app.get_subcommands({})) {
    verbs += " " + sub->get_name();
    known = known || sub->check_name(argv[1]);
  }
  if (!known) {
    std::cerr << "seekbench: error: no verb '" << argv[1] << "' (the verbs:" << verbs
              << "; seekbench --help explains each)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help and --version exit 0
  }
  try {
    if (const int code = RunSemanticsCli(semantics); code >= 0) return code;
    if (run_cmd->parsed() || suite_run_cmd->parsed()) return RunVerb(run);
    if (render_cmd->parsed()) return RenderVerb(render);
    if (video_cmd->parsed()) return VideoVerb(video);
    if (report_cmd->parsed()) return ReportVerb(results);
    if (export_cmd->parsed()) return ExportVerb(results);
    if (merge_cmd->parsed()) return MergeVerb(merge);
    if (regress_cmd->parsed()) return RegressVerb(regress);
    if (compare_cmd->parsed()) return CompareVerb(compare);
    if (slurm_cmd->parsed()) return SlurmVerb(slurm);
    if (train_recognizer->parsed()) return TrainRecognizerVerb(train);
    if (train_calibration->parsed()) return TrainCalibrationVerb(calibrate);
    if (bench_scenes->parsed()) return BenchScenesVerb(bench_sc);
    if (bench_completion->parsed()) return BenchCompletionVerb(bench_co);
    if (bench_arm->parsed()) return BenchArmVerb(bench_arm_args);
    if (bench_planner->parsed()) return BenchPlannerVerb(bench_pl);
    if (bench_suite->parsed()) return BenchSuiteVerb(bench_su);
    if (eval_perception->parsed()) return EvalPerceptionVerb(perc);
    if (bench_perception->parsed()) return BenchPerceptionVerb(bench_perc);
    if (preview->parsed()) return ScenePreviewVerb(scene);
    if (stats->parsed()) return SceneStatsVerb(scene);
    if (catalog_list->parsed()) return CatalogListVerb(catalog);
    if (catalog_render->parsed()) return CatalogRenderVerb(catalog);
    if (catalog_grasps->parsed()) return CatalogGraspsVerb(catalog);
    if (catalog_sheet->parsed()) return CatalogSheetVerb(catalog);
    if (bench_sim->parsed()) {
      bench.episode = !no_episode;
      return BenchSimVerb(bench);
    }
  } catch (const seekbench::ConfigError& e) {
    std::cerr << "seekbench: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "seekbench: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "seekbench: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
