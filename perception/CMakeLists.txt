# The agent's perception: pure stages over sensor data. Links no simulator (DESIGN.md).
add_library(seekbench_perception cloud.cc tabletop.cc object_models.cc recognizer.cc laser_cloud.cc)
add_library(seekbench::perception ALIAS seekbench_perception)
target_link_libraries(seekbench_perception PUBLIC seekbench::core seekbench::robots)

add_executable(perception_test test/cloud_test.cc test/tabletop_test.cc test/recognizer_test.cc
               test/laser_cloud_test.cc)
target_link_libraries(perception_test PRIVATE seekbench::perception GTest::gtest_main)
gtest_discover_tests(perception_test)
