#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "eval/report/buffer_curve.h"
#include "eval/stats/fit_temperature.h"

namespace seekbench::eval {
namespace {

ResultRow Row(const std::string& scores, int target) {
  ResultRow r;
  r.semantic_scores = scores;
  r.target_table = target;
  return r;
}

TEST(FitTemperatureTest, ParsesScoresAndRejectsMalformedOnes) {
  const auto s = ParseScores("[0.5,null,-0.25]");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_DOUBLE_EQ(*s[0], 0.5);
  EXPECT_FALSE(s[1]);
  EXPECT_DOUBLE_EQ(*s[2], -0.25);
  EXPECT_TRUE(ParseScores("[]").empty());
  EXPECT_THROW(ParseScores("0.5,0.2"), std::invalid_argument);
  EXPECT_THROW(ParseScores("[0.5,x]"), std::invalid_argument);
  EXPECT_THROW(ParseScores("[0.5"), std::invalid_argument);
}

TEST(FitTemperatureTest, RecoversTheTemperatureTheTargetsWereDrawnWith) {
  // Targets drawn from softmax(SS / 0.1) over three tables: the fit comes back near 0.1.
  Rng rng(5);
  std::vector<ResultRow> rows;
  const double t = 0.1;
  for (int i = 0; i < 3000; ++i) {
    const double a = rng.Uniform(0.0, 0.6), b = rng.Uniform(0.0, 0.6), c = rng.Uniform(0.0, 0.6);
    const double z = std::exp(a / t) + std::exp(b / t) + std::exp(c / t);
    const double u = rng.Uniform(0.0, 1.0);
    const int target = u < std::exp(a / t) / z                       ? 0
                       : u < (std::exp(a / t) + std::exp(b / t)) / z ? 1
                                                                     : 2;
    char buf[96];
    std::snprintf(buf, sizeof(buf), "[%.6f,%.6f,null,%.6f]", a, b, c);
    rows.push_back(Row(buf, target == 2 ? 3 : target));
  }
  rows.push_back(Row("", 0));            // no scores
  rows.push_back(Row("[0.1,null]", 1));  // the target unseen
  const TemperatureFit f = FitTemperature(rows);
  EXPECT_EQ(f.queries, 3000);
  EXPECT_EQ(f.skipped, 2);
  EXPECT_NEAR(f.temperature, 0.1, 0.012);
  EXPECT_GT(f.mean_log_likelihood, f.uniform_log_likelihood);
  EXPECT_NEAR(f.uniform_log_likelihood, -std::log(3.0), 1e-12);
  EXPECT_THROW(FitTemperature({Row("", 0)}), std::invalid_argument);
}

TEST(BufferCurveTest, PresentObjectsAreCloserToTheTableThanAbsentOnes) {
  const auto words = perception::WordVectors::Open(SEEKBENCH_TEST_WORD_VECTORS);
  EpisodeTrace trace;
  scenes::Table a, b;
  a.name = "A";
  b.name = "B";
  trace.spec.tables = {a, b};
  for (const auto& [category, table] : std::vector<std::pair<std::string, int>>{
           {"hammer", 0}, {"wrench", 0}, {"teddy_bear", 1}, {"ball", 1}}) {
    scenes::ObjectInstance o;
    o.category = category;
    o.table = table;
    trace.spec.objects.push_back(o);
  }
  // Table A's pictures: a tool seen well, then a confusion, then tools again.
  using Labels = std::vector<std::pair<std::string, double>>;
  trace.learned_images = {{0, {1.0, {Labels{{"hammer", 0.8}}}}},
                          {1, {1.5, {Labels{{"ball", 0.9}}}}},
                          {0, {2.0, {Labels{{"toy_car", 0.6}, {"wrench", 0.3}}}}},
                          {0, {3.0, {Labels{{"wrench", 0.7}}, Labels{{"pliers", 0.5}}}}}};
  const auto points = BufferCurve(trace, words);
  ASSERT_EQ(points.size(), 4u);  // 3 pictures of A, 1 of B
  EXPECT_EQ(points[0].table, 0);
  EXPECT_EQ(points[2].images, 3);
  EXPECT_GT(points[2].present, points[2].absent);
  EXPECT_EQ(points[3].table, 1);
  EXPECT_GT(points[3].present, points[3].absent);
  const std::string csv = ::testing::TempDir() + "/curve.buffer.csv";
  WriteBufferCsv(points, trace.spec, csv);
  const auto mean = MeanBufferCurve({csv, csv}, "A");
  ASSERT_EQ(mean.size(), 3u);
  EXPECT_EQ(mean[2].episodes, 2);
  EXPECT_NEAR(mean[2].present, points[2].present, 1e-6);
  EXPECT_TRUE(MeanBufferCurve({csv}, "Z").empty());
}

}  // namespace
}  // namespace seekbench::eval
