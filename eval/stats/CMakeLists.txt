# Statistics over rows: intervals, paired comparisons, the regression gate, the temperature fit.
add_library(seekbench_eval_stats stats.cc paired.cc compare_stores.cc regress.cc fit_temperature.cc)
add_library(seekbench::eval_stats ALIAS seekbench_eval_stats)
target_link_libraries(seekbench_eval_stats
  PUBLIC seekbench::eval_store seekbench::scenarios
  PRIVATE seekbench::code_version nlohmann_json::nlohmann_json)
