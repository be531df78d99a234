#include "perception/calibration.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/rng.h"

namespace seekbench::perception {
namespace {

// Samples whose labels are drawn from softmax(c_g x geometry + c_a x appearance).
std::vector<CalibrationSample> Drawn(const RecognizerCalibration& truth, int n, Rng* rng) {
  std::vector<CalibrationSample> out;
  for (int i = 0; i < n; ++i) {
    CalibrationSample s;
    for (int l = 0; l < 8; ++l) {
      s.geometry.push_back(static_cast<float>(rng->Normal(0, 1.5)));
      s.appearance.push_back(static_cast<float>(rng->Normal(0, 1.0)));
    }
    const std::vector<double> p = CalibratedPosterior(s.geometry, s.appearance, truth);
    double u = rng->Uniform(0, 1);
    s.label = 0;
    while (s.label + 1 < 8 && u > p[s.label]) u -= p[s.label++];
    out.push_back(std::move(s));
  }
  return out;
}

TEST(CalibrationTest, RecoversTheTemperaturesThatDrewTheLabels) {
  Rng rng(3);
  const auto samples = Drawn({2.0, 0.5, {}}, 4000, &rng);
  const CalibrationFit fit = FitCalibration(samples);
  EXPECT_NEAR(fit.calibration.geometry, 2.0, 0.12);
  EXPECT_NEAR(fit.calibration.appearance, 0.5, 0.08);
  EXPECT_LT(fit.nll_after, fit.nll_before);
  EXPECT_EQ(fit.samples, 4000);
  // Calibrated, the top-1 confidence matches its accuracy; at half the temperatures it does not.
  auto top1 = [&](const RecognizerCalibration& c) {
    std::vector<std::pair<double, bool>> out;
    for (const auto& s : samples) {
      const auto p = CalibratedPosterior(s.geometry, s.appearance, c);
      const int best = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
      out.emplace_back(p[best], best == s.label);
    }
    return out;
  };
  EXPECT_LT(ExpectedCalibrationError(top1(fit.calibration)), 0.03);
  EXPECT_GT(ExpectedCalibrationError(top1({1.0, 0.25, {}})), 0.1);
}

TEST(CalibrationTest, SamplesWithoutAKnownLabelAreRefused) {
  CalibrationSample s;
  s.geometry = {0.0f, -1.0f};
  s.label = 5;  // not among the two labels
  EXPECT_THROW(FitCalibration({s}), std::invalid_argument);
  EXPECT_THROW(FitCalibration({}), std::invalid_argument);
}

TEST(CalibrationTest, ReliabilityBinsAndExpectedError) {
  // 10 at 0.9 of which 9 right, 10 at 0.3 of which 3 right: perfectly calibrated.
  std::vector<std::pair<double, bool>> top1;
  for (int i = 0; i < 10; ++i) top1.emplace_back(0.9, i < 9);
  for (int i = 0; i < 10; ++i) top1.emplace_back(0.3, i < 3);
  EXPECT_NEAR(ExpectedCalibrationError(top1, 10), 0.0, 1e-12);
  const auto bins = Reliability(top1, 10);
  ASSERT_EQ(bins.size(), 10u);
  EXPECT_EQ(bins[9].count, 10);
  EXPECT_NEAR(bins[9].accuracy, 0.9, 1e-12);
  EXPECT_EQ(bins[3].count, 10);
  // All 20 right: the error is the mean shortfall of confidence, (0.1 + 0.7) / 2.
  for (auto& [p, c] : top1) c = true;
  EXPECT_NEAR(ExpectedCalibrationError(top1, 10), 0.4, 1e-12);
  EXPECT_TRUE(std::isnan(ExpectedCalibrationError({}, 10)));
}

TEST(CalibrationTest, RecordRoundTripsAndAMissingKeyIsNamed) {
  const auto dir = std::filesystem::temp_directory_path() / "seekbench_calibration_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "c.yml").string();
  CalibrationRecord r;
  r.calibration = {3.25, 0.75, {0.97, 0.02, 0.1, 0.9}};
  r.recognizer_provenance = "rec v1";
  r.provenance = "fit v1";
  r.samples = 12;
  r.nll_before = 2.5;
  r.nll_after = 1.5;
  r.ece_before = 0.4;
  r.ece_after = 0.05;
  SaveCalibration(r, path);
  const CalibrationRecord back = LoadCalibration(path);
  EXPECT_EQ(back.calibration.geometry, 3.25);
  EXPECT_EQ(back.calibration.appearance, 0.75);
  EXPECT_EQ(back.calibration.verification.accept, 0.97);
  EXPECT_EQ(back.calibration.verification.reject, 0.02);
  EXPECT_EQ(back.calibration.verification.associate_m, 0.1);
  EXPECT_EQ(back.calibration.verification.eliminate, 0.9);
  EXPECT_EQ(back.recognizer_provenance, "rec v1");
  EXPECT_EQ(back.samples, 12);
  EXPECT_FALSE(std::filesystem::exists(dir / ".tmp.c.yml"));
  std::ofstream(path) << "%YAML:1.0\n---\nrecognizer_provenance: \"rec v1\"\n";
  try {
    LoadCalibration(path);
    FAIL() << "a file without provenance loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'provenance' missing"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadCalibration((dir / "none.yml").string()), std::runtime_error);
  // Thresholds that cannot decide are refused.
  r.calibration.verification = {0.5, 0.6, 0.1, 0.9};
  SaveCalibration(r, path);
  EXPECT_THROW(LoadCalibration(path), std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(CalibrationTest, TheHotterCueDecides) {
  CalibrationSample s;
  s.geometry = {0.0f, -1.0f, -2.0f};
  s.appearance = {-1.0f, 0.0f, -1.0f};
  const auto flat = CalibratedPosterior(s.geometry, s.appearance, {1.0, 1.0, {}});
  EXPECT_NEAR(flat[0], flat[1], 1e-12);  // the cues disagree, equally weighted
  const auto geometric = CalibratedPosterior(s.geometry, s.appearance, {3.0, 1.0, {}});
  EXPECT_GT(geometric[0], 0.8);
}

}  // namespace
}  // namespace seekbench::perception
