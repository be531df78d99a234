# The suite runner: one process per episode, workers, shards, the store written as rows arrive.
add_library(seekbench_eval_run suite_runner.cc episode_group.cc)
add_library(seekbench::eval_run ALIAS seekbench_eval_run)
target_link_libraries(seekbench_eval_run
  PUBLIC seekbench::eval_store seekbench::scenarios
  PRIVATE seekbench::eval_episode seekbench::eval_report seekbench::eval_replay
          seekbench::code_version)
