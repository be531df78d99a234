# The replay log an episode writes, and the scene it replays into (video, viewer).
add_library(seekbench_eval_replay replay_log.cc replay_scene.cc)
add_library(seekbench::eval_replay ALIAS seekbench_eval_replay)
target_link_libraries(seekbench_eval_replay
  PUBLIC seekbench::eval_episode PRIVATE opencv::core opencv::imgproc opencv::imgcodecs)

# The interactive viewer: its own program (GLFW window), linked by nothing else.
find_package(glfw3 3.3 REQUIRED)
add_executable(seekbench-view viewer.cc)
set_target_properties(seekbench-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${SEEKBENCH_BIN_DIR})
target_link_libraries(seekbench-view PRIVATE seekbench::eval_replay seekbench::sim mujoco::mujoco
                      glfw CLI11::CLI11)
