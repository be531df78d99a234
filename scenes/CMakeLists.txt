add_library(seekbench_scenes scene_spec.cc catalog.cc generate.cc mjcf_writer.cc)
add_library(seekbench::scenes ALIAS seekbench_scenes)
target_link_libraries(seekbench_scenes PUBLIC seekbench::core seekbench::robots)

add_executable(scenes_test test/generate_test.cc)
target_link_libraries(scenes_test PRIVATE seekbench::scenes GTest::gtest_main)
gtest_discover_tests(scenes_test)
