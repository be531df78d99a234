add_library(seekbench_robots shelly_kinematics.cc shelly_mjcf.cc)
add_library(seekbench::robots ALIAS seekbench_robots)
target_link_libraries(seekbench_robots PUBLIC seekbench::core)

add_executable(robots_test test/shelly_kinematics_test.cc)
target_link_libraries(robots_test PRIVATE seekbench::robots GTest::gtest_main)
gtest_discover_tests(robots_test PROPERTIES LABELS unit)
