# What users read: the summary, report.md and report.html, plots, an episode's pictures and
# timeline, and the one function that writes an episode's files.
add_library(seekbench_eval_report report.cc report_html.cc markdown.cc plots.cc summary_format.cc
            buffer_curve.cc timeline.cc topdown.cc world_picture.cc episode_files.cc
            stage_funnel.cc outcomes.cc)
add_library(seekbench::eval_report ALIAS seekbench_eval_report)
target_link_libraries(seekbench_eval_report
  PUBLIC seekbench::eval_stats seekbench::eval_episode seekbench::eval_replay
  PRIVATE seekbench::code_version opencv::core opencv::imgproc opencv::imgcodecs)
# cmark-gfm renders report.md into the self-contained report.html (Debian: libcmark-gfm-dev,
# libcmark-gfm-extensions-dev; no CMake package, so the files are found directly).
find_path(CMARK_GFM_INCLUDE_DIR cmark-gfm.h REQUIRED)
find_library(CMARK_GFM_LIBRARY cmark-gfm REQUIRED)
find_library(CMARK_GFM_EXTENSIONS_LIBRARY cmark-gfm-extensions REQUIRED)
target_include_directories(seekbench_eval_report PRIVATE ${CMARK_GFM_INCLUDE_DIR})
target_link_libraries(seekbench_eval_report
  PRIVATE ${CMARK_GFM_EXTENSIONS_LIBRARY} ${CMARK_GFM_LIBRARY})
