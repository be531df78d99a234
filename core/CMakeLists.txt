add_library(seekbench_core types.cc rng.cc yaml_util.cc json.cc)
add_library(seekbench::core ALIAS seekbench_core)
target_include_directories(seekbench_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(seekbench_core PUBLIC Eigen3::Eigen yaml-cpp)

add_executable(core_test test/rng_test.cc test/types_test.cc test/yaml_util_test.cc)
target_link_libraries(core_test PRIVATE seekbench::core GTest::gtest_main)
gtest_discover_tests(core_test)
