add_library(seekbench_core types.cc rng.cc yaml_util.cc json.cc geometry2d.cc atomic_file.cc)
add_library(seekbench::core ALIAS seekbench_core)
target_include_directories(seekbench_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(seekbench_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)

add_executable(core_test test/rng_test.cc test/types_test.cc test/yaml_util_test.cc
                         test/geometry2d_test.cc test/atomic_file_test.cc)
target_link_libraries(core_test PRIVATE seekbench::core GTest::gtest_main)
gtest_discover_tests(core_test PROPERTIES LABELS unit)

# The code version (core/code_version.h), stamped at every build, not at configure time: the
# script rewrites the file only when the source changed (cmake/CodeVersion.cmake).
set(_code_version_cc ${CMAKE_CURRENT_BINARY_DIR}/code_version.cc)
set(_code_version_cmd ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${_code_version_cc}
    -P ${PROJECT_SOURCE_DIR}/cmake/CodeVersion.cmake)
execute_process(COMMAND ${_code_version_cmd})
add_custom_target(seekbench_code_version_stamp COMMAND ${_code_version_cmd}
                  BYPRODUCTS ${_code_version_cc} VERBATIM)
add_library(seekbench_code_version STATIC ${_code_version_cc})
add_library(seekbench::code_version ALIAS seekbench_code_version)
add_dependencies(seekbench_code_version seekbench_code_version_stamp)
target_include_directories(seekbench_code_version PUBLIC ${PROJECT_SOURCE_DIR})
