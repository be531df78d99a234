#include "eval/stats/regress.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "eval/report/report_html.h"
#include "eval/test/rows.h"

namespace seekbench::eval {
namespace {

scenarios::Suite OneVariant() {
  scenarios::Scenario s;
  s.name = "v";
  s.policies = {"tsp"};
  return scenarios::SuiteOfScenario(s);
}

std::vector<ResultRow> Rows(int successes, int n, double time) {
  std::vector<ResultRow> rows;
  for (int i = 0; i < n; ++i) {
    testing::TestRow r("tsp", i);
    if (i < successes) r.Success();
    rows.push_back(
        r.FirstCorrect(i < successes).Time(time + i).Trajectory("h" + std::to_string(i)));
  }
  return rows;
}

TEST(RegressTest, IdenticalRowsPassAndChangesAreJudgedByTheirBands) {
  const auto suite = OneVariant();
  const Baseline base = MakeBaseline(suite, Rows(30, 40, 10.0), DefaultTolerance());
  EXPECT_EQ(base.rows.size(), 40u);
  EXPECT_EQ(base.code_version, "c1");
  const auto same =
      Regress(base, MakeBaseline(suite, Rows(30, 40, 10.0), DefaultTolerance()), true);
  EXPECT_TRUE(same.identical);
  EXPECT_TRUE(same.passed);
  EXPECT_TRUE(same.moves.empty());
  // One more success: rows differ, so exact mode fails; the bands let it through.
  const Baseline close = MakeBaseline(suite, Rows(31, 40, 10.0), DefaultTolerance());
  EXPECT_FALSE(Regress(base, close, true).passed);
  const auto banded = Regress(base, close, false);
  EXPECT_FALSE(banded.identical);
  EXPECT_EQ(banded.rows_changed, 1);
  EXPECT_TRUE(banded.passed);
  ASSERT_FALSE(banded.moves.empty());
  // Success falls from 0.75 to 0.25: beyond 0.15 and out of the interval.
  const auto worse =
      Regress(base, MakeBaseline(suite, Rows(10, 40, 10.0), DefaultTolerance()), false);
  EXPECT_FALSE(worse.passed);
  const std::string text = FormatRegress(worse, false);
  EXPECT_NE(text.find("REGRESSED v / tsp / success_rate: 0.75 ["), std::string::npos) << text;
  EXPECT_NE(text.find("-> 0.25 ["), std::string::npos) << text;
  EXPECT_NE(text.find("-0.5"), std::string::npos) << text;
  EXPECT_NE(text.find("FAIL"), std::string::npos);
  // Time 30 s slower: out of band; a missing policy fails too.
  EXPECT_FALSE(
      Regress(base, MakeBaseline(suite, Rows(30, 40, 40.0), DefaultTolerance()), false).passed);
  EXPECT_FALSE(Regress(base, MakeBaseline(suite, {}, DefaultTolerance()), false).passed);
}

TEST(RegressTest, APolicysOwnBandFailsInsideTheInterval) {
  const auto suite = OneVariant();
  // 6 of 6 first correct falls to 4 of 6: inside the baseline's wide interval, so the metric's
  // band lets it through; the policy's own band does not.
  auto rows = [](int first) {
    std::vector<ResultRow> r = Rows(6, 6, 10.0);
    for (int i = first; i < 6; ++i) r[i].first_correct = false;
    return r;
  };
  const Baseline loose = MakeBaseline(suite, rows(6), DefaultTolerance());
  EXPECT_TRUE(Regress(loose, MakeBaseline(suite, rows(4), DefaultTolerance()), false).passed);
  auto tight_tolerance = DefaultTolerance();
  tight_tolerance["tsp/p_first_correct"] = 0.0;
  const Baseline tight = MakeBaseline(suite, rows(6), tight_tolerance);
  const auto r = Regress(tight, MakeBaseline(suite, rows(4), tight_tolerance), false);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(FormatRegress(r, false).find("REGRESSED v / tsp / p_first_correct"), std::string::npos);
}

TEST(RegressTest, BaselineRoundTripsThroughJson) {
  const Baseline base = MakeBaseline(OneVariant(), Rows(3, 5, 7.5), {{"success_rate", 0.3}});
  const std::string path = ::testing::TempDir() + "/regress_baseline.json";
  std::ofstream(path) << BaselineJson(base);
  const Baseline back = LoadBaseline(path);
  EXPECT_EQ(back.suite, base.suite);
  EXPECT_EQ(back.rows, base.rows);
  EXPECT_EQ(back.tolerance, base.tolerance);
  ASSERT_EQ(back.metrics.size(), base.metrics.size());
  EXPECT_TRUE(Regress(base, back, true).identical);
  EXPECT_TRUE(Regress(base, back, true).moves.empty());
  std::ofstream(path) << "{\"suite\": 3}";
  EXPECT_THROW(LoadBaseline(path), ConfigError);
  EXPECT_THROW(LoadBaseline("/no/such/baseline.json"), ConfigError);
}

TEST(ReportHtmlTest, Base64MatchesRfc4648) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

}  // namespace
}  // namespace seekbench::eval
