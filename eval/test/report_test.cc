#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "eval/report/markdown.h"
#include "eval/report/report.h"
#include "eval/store/episode_id.h"
#include "eval/test/rows.h"

namespace seekbench::eval {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

TEST(MarkdownTest, TextEscapesMarkupAndKeepsWords) {
  EXPECT_EQ(MarkdownText("thesis_ch8_deliver"), "thesis_ch8_deliver");
  EXPECT_EQ(MarkdownText("<script>alert(1)</script>"), "\\<script\\>alert(1)\\</script\\>");
  EXPECT_EQ(MarkdownText("a|b\\c *d* _e_ [f](g) &amp;"),
            "a\\|b\\\\c \\*d\\* \\_e\\_ \\[f\\](g) \\&amp;");
  EXPECT_EQ(MarkdownText("two\nlines\t"), "two lines ");
}

TEST(MarkdownTest, CodeSpansAndFencesOutlastTheBackticksInside) {
  EXPECT_EQ(MarkdownCode("a.yaml"), "`a.yaml`");
  EXPECT_EQ(MarkdownCode("a``b"), "```a``b```");
  EXPECT_EQ(MarkdownCode("`x"), "`` `x ``");
  EXPECT_EQ(MarkdownFence("plain\ntext\n"), "```");
  EXPECT_EQ(MarkdownFence("a\n````\nb``` not at the start\n"), "`````");
  EXPECT_EQ(MarkdownFence("  ```\n"), "````");  // an indented fence closes a block too
}

// Strings from the user's files (the scenario's path, what the timeline quotes, a store's
// failure reasons) reach report.md escaped and report.html as text, never as markup.
TEST(ReportTest, HostileStringsAreShownAsTextNeverAsMarkup) {
  const std::string dir = ::testing::TempDir() + "/report_hostile";
  std::filesystem::remove_all(dir);
  scenarios::Suite suite;
  suite.name = "hostile";
  suite.source_file = "/tmp/<script>alert(1)</script>`x`/a.yaml";
  scenarios::SuiteVariant v;
  v.id = "v";
  v.scenario.name = "v";
  v.scenario.policies = {"random"};
  v.scenario.seeds = {0, 0};
  suite.variants.push_back(v);
  ResultRow row = testing::TestRow("random", 0);
  row.failure_reason = "<img src=x onerror=alert(2)>";
  const std::string timeline = dir + "/episodes/" + EpisodeId("v", "random", 0) + ".timeline.txt";
  std::filesystem::create_directories(std::filesystem::path(timeline).parent_path());
  std::ofstream(timeline)
      << "0.0 s  query 0: bring me the <script>alert(3)</script>\n"
         "```\n"
         "<b>after a fence</b>\n";
  WriteReport(dir, suite, {row});

  const std::string md = Slurp(dir + "/report.md");
  EXPECT_NE(md.find("``/tmp/<script>alert(1)</script>`x`/a.yaml``"), std::string::npos) << md;
  EXPECT_NE(md.find("\\<img src=x onerror=alert(2)\\>"), std::string::npos) << md;
  EXPECT_NE(md.find("````text\n0.0 s  query 0: bring me the <script>alert(3)</script>\n```\n"),
            std::string::npos)
      << md;

  const std::string html = Slurp(dir + "/report.html");
  for (const char* markup : {"<script", "<img src=x", "<b>after", "raw HTML omitted"}) {
    EXPECT_EQ(html.find(markup), std::string::npos) << markup << " in\n" << html;
  }
  for (const char* text : {"&lt;script&gt;alert(1)&lt;/script&gt;`x`/a.yaml",
                           "&lt;img src=x onerror=alert(2)&gt;",
                           "bring me the &lt;script&gt;alert(3)&lt;/script&gt;\n```\n"
                           "&lt;b&gt;after a fence&lt;/b&gt;"}) {
    EXPECT_NE(html.find(text), std::string::npos) << text << " not in\n" << html;
  }
}

}  // namespace
}  // namespace seekbench::eval
