#include "eval/stats/stats.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/json.h"
#include "eval/report/summary_format.h"
#include "eval/test/rows.h"

namespace seekbench::eval {
namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

ResultRow Row(const std::string& policy, long long seed, bool success, bool first_correct,
              std::optional<double> time_s, double path_m) {
  testing::TestRow row(policy, seed);
  if (success) row.Success();
  return row.Time(time_s).FirstCorrect(first_correct).Path(path_m);
}

// random: 3 rows, 2 successes, 1 first-correct, times {10, -, 20}, paths {1, 2, 6}.
// tsp: 2 rows, no times. zeta and alpha are not in the order.
std::vector<ResultRow> SampleRows() {
  std::vector<ResultRow> rows = {Row("zeta", 0, true, true, 5.0, 1.0),
                                 Row("random", 0, true, true, 10.0, 1.0),
                                 Row("tsp", 0, false, false, std::nullopt, 4.0),
                                 Row("random", 1, false, false, std::nullopt, 2.0),
                                 Row("alpha", 0, false, false, std::nullopt, 3.0),
                                 Row("random", 2, true, false, 20.0, 6.0),
                                 Row("tsp", 1, false, false, std::nullopt, 5.0)};
  // Navigation figures for random: SPL where the target was reachable, collisions, the
  // localization error where it was measured, replans.
  rows[1].spl = 0.5, rows[3].spl = 0.0, rows[5].spl = 0.25;
  rows[1].collisions = 1, rows[5].collisions = 2;
  rows[1].localization_error_m = 0.01, rows[5].localization_error_m = 0.03;
  rows[3].replans = 3;
  return rows;
}

const std::vector<std::string> kOrder = {"tsp", "oracle", "random"};

TEST(WilsonIntervalTest, KnownValues) {
  const Interval eight = WilsonInterval(8, 10);
  EXPECT_NEAR(eight.lo, 0.4902, 1e-3);
  EXPECT_NEAR(eight.hi, 0.9433, 1e-3);
  const Interval none = WilsonInterval(0, 10);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.2775, 1e-3);
  const Interval all = WilsonInterval(10, 10);
  EXPECT_NEAR(all.lo, 0.7225, 1e-3);
  EXPECT_EQ(all.hi, 1.0);
  const Interval half = WilsonInterval(50, 100);
  EXPECT_NEAR(half.lo, 0.4038, 1e-3);
  EXPECT_NEAR(half.hi, 0.5962, 1e-3);
}

TEST(WilsonIntervalTest, IsSymmetricAndContainsTheRate) {
  for (int s = 0; s <= 7; ++s) {
    const Interval a = WilsonInterval(s, 7);
    const Interval b = WilsonInterval(7 - s, 7);
    EXPECT_NEAR(a.lo, 1.0 - b.hi, 1e-12);
    EXPECT_LE(a.lo, s / 7.0);
    EXPECT_GE(a.hi, s / 7.0);
  }
  const Interval narrow = WilsonInterval(8, 10, 1.0);
  const Interval wide = WilsonInterval(8, 10);
  EXPECT_GT(narrow.lo, wide.lo);
  EXPECT_LT(narrow.hi, wide.hi);
}

TEST(WilsonIntervalTest, NoTrialsMeansNoInformation) {
  const Interval empty = WilsonInterval(0, 0);
  EXPECT_EQ(empty.lo, 0.0);
  EXPECT_EQ(empty.hi, 1.0);
}

TEST(WilsonIntervalTest, RejectsBadCounts) {
  EXPECT_THROW(WilsonInterval(11, 10), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(-1, 10), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(0, -1), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(1, 2, 0.0), std::invalid_argument);
  try {
    WilsonInterval(11, 10);
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "successes 11, n 10")) << e.what();
  }
}

TEST(SummarizeTest, FollowsPolicyOrderThenSortedRest) {
  const std::vector<PolicySummary> summaries = Summarize(SampleRows(), kOrder);
  std::vector<std::string> names;
  for (const PolicySummary& s : summaries) names.push_back(s.policy);
  EXPECT_EQ(names, (std::vector<std::string>{"tsp", "oracle", "random", "alpha", "zeta"}));
}

TEST(SummarizeTest, CountsRatesAndMeans) {
  const std::vector<PolicySummary> summaries = Summarize(SampleRows(), kOrder);
  const PolicySummary& random = summaries[2];
  EXPECT_EQ(random.episodes, 3);
  EXPECT_EQ(random.successes, 2);
  EXPECT_DOUBLE_EQ(random.success_rate, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(random.success_rate_ci95.lo, WilsonInterval(2, 3).lo);
  EXPECT_DOUBLE_EQ(random.success_rate_ci95.hi, WilsonInterval(2, 3).hi);
  EXPECT_DOUBLE_EQ(random.p_first_correct, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(random.p_first_correct_ci95.hi, WilsonInterval(1, 3).hi);
  ASSERT_TRUE(random.mean_time_to_container_s.has_value());
  EXPECT_DOUBLE_EQ(*random.mean_time_to_container_s, 15.0);  // the missing time is skipped
  EXPECT_EQ(random.time_samples, 2);
  ASSERT_TRUE(random.mean_path_length_m.has_value());
  EXPECT_DOUBLE_EQ(*random.mean_path_length_m, 3.0);

  const PolicySummary& tsp = summaries[0];
  EXPECT_EQ(tsp.episodes, 2);
  EXPECT_EQ(tsp.successes, 0);
  EXPECT_EQ(tsp.mean_time_to_container_s, std::nullopt);
  EXPECT_EQ(tsp.time_samples, 0);
  EXPECT_DOUBLE_EQ(*tsp.mean_path_length_m, 4.5);
}

TEST(SummarizeTest, PolicyWithoutRowsIsEmpty) {
  const PolicySummary oracle = Summarize(SampleRows(), kOrder)[1];
  EXPECT_EQ(oracle.policy, "oracle");
  EXPECT_EQ(oracle.episodes, 0);
  EXPECT_EQ(oracle.successes, 0);
  EXPECT_EQ(oracle.success_rate_ci95.lo, 0.0);
  EXPECT_EQ(oracle.success_rate_ci95.hi, 1.0);
  EXPECT_EQ(oracle.mean_time_to_container_s, std::nullopt);
  EXPECT_EQ(oracle.mean_path_length_m, std::nullopt);
  EXPECT_TRUE(Summarize({}, {}).empty());
}

TEST(SummarizeTest, RejectsBadInput) {
  EXPECT_THROW(Summarize({}, {"tsp", "tsp"}), std::invalid_argument);
  // A status is one of two words wherever rows are read back (store, row transport).
  EXPECT_EQ(ParseRowStatus("success"), RowStatus::kSuccess);
  EXPECT_EQ(ParseRowStatus("failure"), RowStatus::kFailure);
  try {
    ParseRowStatus("crashed");
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "row status 'crashed'")) << e.what();
  }
}

// The policy named `name` in a summary's "policies", or null.
Json Policy(const Json& summary, const std::string& name) {
  for (const Json& p : summary.at("policies"))
    if (p.at("policy") == name) return p;
  return nullptr;
}

// Each of `expected`'s keys has its value in `actual` (numbers compared by value).
void ExpectFields(const Json& actual, const std::string& expected) {
  const Json want = Json::parse(expected);
  for (const auto& [key, value] : want.items()) {
    ASSERT_TRUE(actual.contains(key)) << key << " missing from " << actual;
    EXPECT_EQ(actual.at(key), value) << key << " in " << actual;
  }
}

TEST(SummaryJsonTest, IsOneObjectWithNullsForMissingValues) {
  const std::string text = SummaryJson("smoke", Summarize(SampleRows(), kOrder));
  EXPECT_FALSE(Contains(text, "\n"));
  const Json json = Json::parse(text);
  EXPECT_EQ(json.at("suite"), "smoke");
  EXPECT_EQ(json.at("policies").at(0).at("policy"), "tsp");
  // Every policy's keys, in this order.
  std::vector<std::string> keys;
  const Json random = Policy(json, "random");
  for (const auto& [key, value] : random.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "policy",
                      "episodes",
                      "successes",
                      "success_rate",
                      "success_rate_ci95",
                      "p_first_correct",
                      "p_first_correct_ci95",
                      "mean_time_to_container_s",
                      "mean_time_to_container_ci95",
                      "median_time_to_container_s",
                      "median_time_to_container_ci95",
                      "time_samples",
                      "mean_path_length_m",
                      "mean_path_length_ci95",
                      "mean_spl",
                      "mean_spl_ci95",
                      "collisions_per_query",
                      "collisions_per_query_ci95",
                      "mean_localization_error_m",
                      "mean_localization_error_ci95",
                      "replans_per_query",
                      "replans_per_query_ci95",
                  }));
  ExpectFields(Policy(json, "random"), R"({"episodes": 3, "successes": 2,
      "success_rate": 0.6666666666666666,
      "mean_time_to_container_s": 15, "mean_time_to_container_ci95": [10, 20],
      "median_time_to_container_s": 15, "median_time_to_container_ci95": [10, 20],
      "time_samples": 2, "mean_path_length_m": 3, "mean_path_length_ci95": [1, 6],
      "mean_spl": 0.25, "mean_spl_ci95": [0, 0.5],
      "collisions_per_query": 1, "collisions_per_query_ci95": [0, 2],
      "mean_localization_error_m": 0.02, "mean_localization_error_ci95": [0.01, 0.03],
      "replans_per_query": 1, "replans_per_query_ci95": [0, 3]})");
  // tsp has rows but no times; oracle has no rows at all.
  ExpectFields(Policy(json, "tsp"), R"({"episodes": 2, "successes": 0, "success_rate": 0,
      "mean_time_to_container_s": null, "mean_time_to_container_ci95": null,
      "median_time_to_container_s": null, "median_time_to_container_ci95": null,
      "time_samples": 0, "mean_path_length_m": 4.5, "mean_path_length_ci95": [4, 5],
      "mean_spl": null, "mean_spl_ci95": null,
      "collisions_per_query": 0, "collisions_per_query_ci95": [0, 0],
      "mean_localization_error_m": null, "mean_localization_error_ci95": null,
      "replans_per_query": 0, "replans_per_query_ci95": [0, 0]})");
  EXPECT_EQ(Policy(json, "tsp").at("success_rate_ci95").at(0), 0);
  ExpectFields(Policy(json, "oracle"), R"({"episodes": 0, "successes": 0,
      "success_rate": null, "success_rate_ci95": [0, 1],
      "p_first_correct": null, "p_first_correct_ci95": [0, 1],
      "mean_time_to_container_s": null, "mean_time_to_container_ci95": null,
      "median_time_to_container_s": null, "median_time_to_container_ci95": null,
      "time_samples": 0, "mean_path_length_m": null, "mean_path_length_ci95": null,
      "mean_spl": null, "mean_spl_ci95": null,
      "collisions_per_query": null, "collisions_per_query_ci95": null,
      "mean_localization_error_m": null, "mean_localization_error_ci95": null,
      "replans_per_query": null, "replans_per_query_ci95": null})");
}

TEST(SummaryJsonTest, NumbersRoundTrip) {
  PolicySummary s;
  s.policy = "p";
  s.episodes = 3;
  s.success_rate = 0.1 + 0.2;  // 0.30000000000000004
  s.mean_path_length_m = 1.0 / 3.0;
  const Json json = Json::parse(SummaryJson("x", {s}));
  EXPECT_EQ(Policy(json, "p").at("success_rate").get<double>(), 0.1 + 0.2);
  EXPECT_EQ(Policy(json, "p").at("mean_path_length_m").get<double>(), 1.0 / 3.0);
}

TEST(SummaryJsonTest, EscapesStrings) {
  PolicySummary s;
  s.policy = "tab\there";
  const std::string text = SummaryJson("a\"b\\c\nd\x01", {s});
  EXPECT_TRUE(Contains(text, R"({"suite":"a\"b\\c\nd\u0001")")) << text;
  EXPECT_TRUE(Contains(text, R"("policy":"tab\there")")) << text;
  EXPECT_EQ(Json::parse(text).at("suite"), "a\"b\\c\nd\x01");
}

TEST(SummaryTableTest, IsAlignedAndShowsEveryPolicy) {
  const std::string table = FormatSummaryTable(Summarize(SampleRows(), kOrder));
  for (const char* name : {"tsp", "oracle", "random", "alpha", "zeta"}) {
    EXPECT_TRUE(Contains(table, name)) << table;
  }
  for (const char* header : {"policy", "episodes", "success", "P(first correct)",
                             "mean time to container (s)", "mean path (m)"}) {
    EXPECT_TRUE(Contains(table, header)) << table;
  }
  EXPECT_TRUE(Contains(table, "0.67 [0.21, 0.94]")) << table;
  EXPECT_TRUE(Contains(table, "15.0")) << table;

  std::istringstream lines(table);
  std::string line;
  std::vector<std::string> all;
  while (std::getline(lines, line)) all.push_back(line);
  ASSERT_EQ(all.size(), 7u);  // header, rule, five policies
  for (const std::string& l : all) EXPECT_EQ(l.size(), all[0].size()) << table;
  // oracle has no rows: every value but the count is missing.
  EXPECT_EQ(all[3].rfind("oracle", 0), 0u);
  EXPECT_EQ(all[3].back(), '-');
}

TEST(SummaryMarkdownTest, IsAGithubTable) {
  std::vector<PolicySummary> summaries = Summarize(SampleRows(), kOrder);
  summaries[0].policy = "a|b";
  const std::string md = SummaryMarkdown(summaries);
  EXPECT_EQ(md.rfind("| policy | episodes | success | P(first correct) | "
                     "mean time to container (s) | median time (s) | mean path (m) | SPL | "
                     "collisions/q | "
                     "loc. error (m) | replans/q |\n|:---|",
                     0),
            0u)
      << md;
  EXPECT_TRUE(
      Contains(md,
               "| a\\|b | 2 | 0.00 [0.00, 0.66] | 0.00 [0.00, 0.66] | - | - | 4.5 [4.0, 5.0] "
               "| - | 0.00 [0.00, 0.00] | - | 0.00 [0.00, 0.00] |\n"))
      << md;
  EXPECT_TRUE(Contains(md, "| oracle | 0 | - | - | - | - | - | - | - | - | - |\n")) << md;
  EXPECT_TRUE(Contains(
      md,
      "| random | 3 | 0.67 [0.21, 0.94] | 0.33 [0.06, 0.79] | 15.0 [10.0, 20.0] | 15.0 [10.0, "
      "20.0] | 3.0 [1.0, 6.0] | 0.25 [0.00, 0.50] | 1.00 [0.00, 2.00] | 0.020 [0.010, 0.030] | "
      "1.00 [0.00, 3.00] |"))
      << md;
}

}  // namespace
}  // namespace seekbench::eval

namespace seekbench::eval {
namespace {

TEST(BootstrapTest, MeanIntervalIsSeededAndCoversTheMean) {
  std::vector<double> v;
  for (int i = 0; i < 40; ++i) v.push_back(10.0 + (i % 7) * 3.0);
  double mean = 0;
  for (double x : v) mean += x;
  mean /= v.size();
  const Interval a = BootstrapMeanInterval(v), b = BootstrapMeanInterval(v);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_LT(a.lo, mean);
  EXPECT_GT(a.hi, mean);
  // Four times the data: about half the width.
  std::vector<double> more;
  for (int k = 0; k < 4; ++k) more.insert(more.end(), v.begin(), v.end());
  const Interval c = BootstrapMeanInterval(more);
  EXPECT_NEAR((c.hi - c.lo) / (a.hi - a.lo), 0.5, 0.15);
  EXPECT_EQ(BootstrapMeanInterval({5.0}).lo, 5.0);
  EXPECT_THROW(BootstrapMeanInterval({}), std::invalid_argument);
}

TEST(BootstrapTest, SummariesCarryTheTimeInterval) {
  std::vector<ResultRow> rows;
  for (int i = 0; i < 10; ++i) {
    ResultRow r;
    r.policy = "tsp";
    r.seed = i;
    r.status = RowStatus::kSuccess;
    r.time_to_container_s = 10.0 + i;
    rows.push_back(r);
  }
  const auto s = Summarize(rows, {"tsp"});
  ASSERT_TRUE(s[0].mean_time_to_container_ci95);
  EXPECT_LT(s[0].mean_time_to_container_ci95->lo, 14.5);
  EXPECT_GT(s[0].mean_time_to_container_ci95->hi, 14.5);
}

}  // namespace
}  // namespace seekbench::eval
