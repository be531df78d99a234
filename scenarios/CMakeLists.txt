add_library(seekbench_scenarios scenario.cc suite.cc)
add_library(seekbench::scenarios ALIAS seekbench_scenarios)
# scenes/ and planning/ only for the params structs the loader binds (SceneParams, AgentParams).
target_link_libraries(seekbench_scenarios PUBLIC seekbench::core seekbench::scenes
                      seekbench::planning)

add_executable(scenarios_test test/scenario_test.cc test/suite_test.cc)
target_link_libraries(scenarios_test PRIVATE seekbench::scenarios GTest::gtest_main)
target_compile_definitions(scenarios_test PRIVATE SEEKBENCH_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(scenarios_test PROPERTIES LABELS unit)
