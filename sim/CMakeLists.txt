add_library(seekbench_sim world.cc resting_objects.cc gl_context.cc renderer.cc sensors.cc video.cc)
add_library(seekbench::sim ALIAS seekbench_sim)
target_include_directories(seekbench_sim PRIVATE ${OSMesa_INCLUDE_DIR})
target_link_libraries(seekbench_sim
  PUBLIC seekbench::core seekbench::robots seekbench::scenes mujoco::mujoco
  PRIVATE ${CMAKE_DL_LIBS} opencv::core opencv::imgproc opencv::imgcodecs opencv::videoio)

add_executable(sim_test test/world_test.cc test/grasp_sim_test.cc test/resting_objects_test.cc test/catalog_sim_test.cc
                        test/people_sim_test.cc
                        test/renderer_test.cc
                        test/sensors_test.cc test/video_test.cc)
target_link_libraries(sim_test PRIVATE seekbench::sim GTest::gtest_main opencv::core
                      opencv::videoio)
gtest_discover_tests(sim_test PROPERTIES LABELS integration)
