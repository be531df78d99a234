# The `bench` verbs: the harness and the stack against bare baselines, side by side.
add_library(seekbench_eval_bench bench_sim.cc bench_scenes.cc bench_planner.cc bench_suite.cc
            bench_completion.cc bench_arm.cc
            bench_perception.cc bench_util.cc)
add_library(seekbench::eval_bench ALIAS seekbench_eval_bench)
target_link_libraries(seekbench_eval_bench
  PUBLIC seekbench::scenarios
  PRIVATE seekbench::eval_episode seekbench::eval_offline seekbench::eval_report
          seekbench::eval_run mujoco::mujoco opencv::core opencv::imgproc
          opencv::imgcodecs)
