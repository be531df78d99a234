add_library(seekbench_eval result_store.cc stats.cc summary_format.cc)
add_library(seekbench::eval ALIAS seekbench_eval)
target_link_libraries(seekbench_eval PUBLIC seekbench::core PRIVATE SQLite::SQLite3)

add_executable(eval_test test/result_store_test.cc test/stats_test.cc)
target_link_libraries(eval_test PRIVATE seekbench::eval SQLite::SQLite3 GTest::gtest_main)
gtest_discover_tests(eval_test)
