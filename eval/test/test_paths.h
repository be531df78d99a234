#pragma once
// Paths the build passes to the eval tests.
#ifndef SEEKBENCH_TEST_MODELS
#error "SEEKBENCH_TEST_MODELS must be defined by the build"
#endif
#include <string>

namespace seekbench::eval::testing {
inline const char* kModels = SEEKBENCH_TEST_MODELS;  // trained once by the ctest fixture
/// Its calibration, fitted by the same fixture (eval/episode/models.h: CalibrationPath).
inline std::string ModelsCalibration() {
  std::string s = kModels;
  return s.substr(0, s.size() - std::string(".yml.gz").size()) + ".calibration.yml";
}
inline const char* kSeekbench = SEEKBENCH_BINARY;  // the CLI under test
inline const char* kSourceDir = SEEKBENCH_SOURCE_DIR;
}  // namespace seekbench::eval::testing
