#include "perception/recognizer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/error.h"

namespace seekbench::perception {
namespace {

ObjectModelDb TwoModels() {
  ObjectModelDb db;
  db.models.push_back(FitModel("mug", {{{0.08, 0.08, 0.10}, {0.9f, 0.9f, 0.9f}},
                                       {{0.09, 0.08, 0.11}, {0.85f, 0.88f, 0.9f}}}));
  db.models.push_back(FitModel("book", {{{0.24, 0.17, 0.04}, {0.7f, 0.15f, 0.4f}},
                                        {{0.23, 0.16, 0.05}, {0.65f, 0.2f, 0.35f}}}));
  return db;
}

TEST(RecognizerTest, PicksTheClosestModelWithConfidence) {
  const ObjectModelDb db = TwoModels();
  const Recognition r = Recognize({{0.085, 0.08, 0.105}, {0.88f, 0.9f, 0.9f}}, db, {});
  EXPECT_EQ(r.label, "mug");
  EXPECT_GT(r.confidence, 0.99);
  ASSERT_EQ(r.top_k.size(), 2u);
  EXPECT_EQ(r.top_k[1].first, "book");
  EXPECT_THROW(Recognize({}, ObjectModelDb{}, {}), std::invalid_argument);
}

TEST(RecognizerTest, FarFromEveryModelIsUnknown) {
  const Recognition r = Recognize({{0.5, 0.5, 0.5}, {0.0f, 1.0f, 0.0f}}, TwoModels(), {});
  EXPECT_EQ(r.label, kUnknownLabel);
  EXPECT_EQ(r.confidence, 0.0);
  EXPECT_FALSE(r.top_k.empty());
}

TEST(ObjectModelDbTest, YamlRoundTripAndErrors) {
  const ObjectModelDb db = TwoModels();
  const std::string path = ::testing::TempDir() + "/models.yaml";
  db.SaveYaml(path);
  const ObjectModelDb back = ObjectModelDb::LoadYaml(path);
  ASSERT_EQ(back.models.size(), 2u);
  EXPECT_NEAR(back.models[1].mean.extent_m.x(), db.models[1].mean.extent_m.x(), 1e-5);
  EXPECT_EQ(back.Find("mug")->views, 2);
  const std::string bad = ::testing::TempDir() + "/bad_models.yaml";
  {
    std::FILE* f = std::fopen(bad.c_str(), "w");
    std::fputs("models:\n  - label: mug\n    extent_m: [1, 2]\n", f);
    std::fclose(f);
  }
  try {
    ObjectModelDb::LoadYaml(bad);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("models[0].extent_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seekbench::perception
