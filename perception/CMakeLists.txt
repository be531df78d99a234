# The agent's perception: pure stages over sensor data. Links no simulator (DESIGN.md).
add_library(seekbench_perception cloud.cc tabletop.cc table_detection.cc attention.cc
            object_features.cc recognizer.cc calibration.cc inspect.cc plain_chain.cc laser_cloud.cc
            word_vectors.cc word_vectors_convert.cc query.cc semantic_memory.cc shape_completion.cc
            verification.cc
            internal/pcl_cloud.cc)
add_library(seekbench::perception ALIAS seekbench_perception)
target_link_libraries(seekbench_perception PUBLIC seekbench::core seekbench::robots
  PRIVATE pcl_common pcl_filters pcl_sample_consensus pcl_segmentation pcl_search pcl_kdtree
          pcl_octree
          pcl_features pcl_surface FLANN::FLANN opencv::core opencv::imgproc opencv::ml
          opencv::objdetect nlohmann_json::nlohmann_json)

add_executable(perception_test test/cloud_test.cc test/tabletop_test.cc test/recognizer_test.cc
               test/laser_cloud_test.cc test/table_detection_test.cc test/attention_test.cc
               test/inspect_test.cc test/word_vectors_test.cc test/query_test.cc
               test/semantic_memory_test.cc test/shape_completion_test.cc
               test/calibration_test.cc test/verification_test.cc)
target_link_libraries(perception_test PRIVATE seekbench::perception GTest::gtest_main)
target_compile_definitions(perception_test PRIVATE
  SEEKBENCH_TEST_WORD_VECTORS="${SEEKBENCH_UNIT_WORD_VECTORS}")
gtest_discover_tests(perception_test PROPERTIES LABELS unit)
