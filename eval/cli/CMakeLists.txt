# The command line: main and the thin verbs over the libraries above.
add_library(seekbench_eval_cli verb_run.cc verb_render.cc verb_train.cc verb_scene.cc
            verb_catalog.cc verb_perception.cc verb_semantics.cc verb_results.cc verb_slurm.cc
            verb_video.cc verb_calibrate.cc)
add_library(seekbench::eval_cli ALIAS seekbench_eval_cli)
target_link_libraries(seekbench_eval_cli
  PUBLIC seekbench::eval_bench seekbench::eval_store seekbench::scenarios
  PRIVATE seekbench::eval_episode seekbench::eval_offline seekbench::eval_replay
          seekbench::eval_report seekbench::eval_run seekbench::eval_stats seekbench::code_version
          opencv::core opencv::imgproc opencv::imgcodecs)

add_executable(seekbench main.cc)
set_target_properties(seekbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${SEEKBENCH_BIN_DIR})
target_link_libraries(seekbench PRIVATE seekbench::eval_cli seekbench::eval_run
                      seekbench::code_version CLI11::CLI11)
