# Offline learning and measurement: the recognizer's training, the perception evaluation and
# the shape-completion evaluation and the arm planner's staged approaches.
add_library(seekbench_eval_offline train_recognizer.cc perception_eval.cc staged_view.cc
            completion_eval.cc arm_eval.cc catalog_grasps.cc)
add_library(seekbench::eval_offline ALIAS seekbench_eval_offline)
target_link_libraries(seekbench_eval_offline
  PUBLIC seekbench::eval_episode
  PRIVATE seekbench::code_version opencv::core)
