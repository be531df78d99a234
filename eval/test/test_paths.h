#pragma once
// Paths the build passes to the eval tests.
#ifndef SEEKBENCH_TEST_MODELS
#error "SEEKBENCH_TEST_MODELS must be defined by the build"
#endif
namespace seekbench::eval::testing {
inline const char* kModels = SEEKBENCH_TEST_MODELS;  // trained once by the ctest fixture
inline const char* kSeekbench = SEEKBENCH_BINARY;    // the CLI under test
inline const char* kSourceDir = SEEKBENCH_SOURCE_DIR;
}  // namespace seekbench::eval::testing
