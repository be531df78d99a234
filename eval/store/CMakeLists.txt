# The result store (SQLite), its row transport between processes, and the exports.
add_library(seekbench_eval_store result_store.cc row_io.cc export.cc)
add_library(seekbench::eval_store ALIAS seekbench_eval_store)
target_link_libraries(seekbench_eval_store PUBLIC seekbench::core PRIVATE SQLite::SQLite3)
