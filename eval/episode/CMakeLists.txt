# One episode in one process: the home built from the scenario, the agent on the simulator,
# the judge, the ground truth that privileged runs are given, and the scenario loaders.
add_library(seekbench_eval_episode episode.cc judge.cc scene_to_map.cc ground_truth.cc load.cc
            models.cc stages.cc true_grasps.cc)
add_library(seekbench::eval_episode ALIAS seekbench_eval_episode)
target_link_libraries(seekbench_eval_episode
  PUBLIC seekbench::eval_store seekbench::scenarios seekbench::scenes seekbench::planning
         seekbench::perception seekbench::sim
  PRIVATE seekbench::code_version)
