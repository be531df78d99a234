add_library(seekbench_scenes scene_spec.cc people.cc catalog.cc home_prior.cc generate.cc procedural.cc validate.cc
            hazards.cc mjcf_writer.cc scene_json.cc mesh.cc texture.cc object_geometry.cc)
add_library(seekbench::scenes ALIAS seekbench_scenes)
target_link_libraries(seekbench_scenes PUBLIC seekbench::core seekbench::robots
                      PRIVATE opencv::core opencv::imgproc)
target_compile_definitions(seekbench_scenes PRIVATE SEEKBENCH_SCENES_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

add_executable(scenes_test test/generate_test.cc test/procedural_test.cc test/catalog_test.cc
               test/people_test.cc)
target_link_libraries(scenes_test PRIVATE seekbench::scenes GTest::gtest_main)
gtest_discover_tests(scenes_test PROPERTIES LABELS unit)
