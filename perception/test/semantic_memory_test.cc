#include "perception/semantic_memory.h"

#include <gtest/gtest.h>

namespace seekbench::perception {
namespace {

using Labels = std::vector<std::pair<std::string, double>>;

LabelledImage Image(double t, const std::vector<Labels>& objects) { return {t, objects}; }

class SemanticMemoryTest : public ::testing::Test {
 protected:
  const WordVectors v_ = WordVectors::Open(SEEKBENCH_TEST_WORD_VECTORS);
};

TEST_F(SemanticMemoryTest, ContainersRankByTheSimilarityOfTheirLabelsToTheQuery) {
  SemanticMemory m(&v_, 3, 30);
  m.Add(0, Image(0, {{{"hammer", 0.9}}, {{"screwdriver", 0.7}, {"wrench", 0.2}}}));
  m.Add(1, Image(0, {{{"teddy_bear", 0.6}, {"toy_car", 0.3}}, {{"ball", 0.8}}}));
  const Embedding q = QueryVector(ParseQuery("bring me the pliers"), v_);
  ASSERT_TRUE(m.Similarity(q, 0));
  EXPECT_GT(*m.Similarity(q, 0), *m.Similarity(q, 1));
  const Embedding toy = QueryVector(ParseQuery("a toy"), v_);
  EXPECT_GT(*m.Similarity(toy, 1), *m.Similarity(toy, 0));
  // Never seen, or a query of unknown words: no similarity, not a zero.
  EXPECT_FALSE(m.Similarity(q, 2));
  EXPECT_FALSE(m.Similarity(QueryVector(ParseQuery("zxqv"), v_), 0));
  // The container vector is the posterior-weighted mean, normalized.
  const Eigen::VectorXf expected =
      (0.9f * v_.Phrase("hammer").vector + 0.7f * v_.Phrase("screwdriver").vector +
       0.2f * v_.Phrase("wrench").vector)
          .normalized();
  EXPECT_NEAR((m.ContainerVector(0).vector - expected).norm(), 0.0, 1e-5);
}

TEST_F(SemanticMemoryTest, PicturesWithoutLabelsGiveNoSimilarity) {
  // A recognizer that returned nothing: the table was seen, but there is nothing to rank by.
  SemanticMemory m(&v_, 1, 30);
  m.Add(0, Image(0, {}));
  m.Add(0, Image(1, {{{"unknown", 0.9}}}));
  EXPECT_EQ(m.Images(0).size(), 2u);
  EXPECT_TRUE(m.ContainerVector(0).empty());
  EXPECT_FALSE(m.Similarity(v_.Phrase("mug"), 0));
  EXPECT_EQ(m.DirectMatchScore(ParseQuery("a mug"), 0), 0);  // seen: a score, of nothing
}

TEST_F(SemanticMemoryTest, TheBufferKeepsTheLastImagesOnly) {
  SemanticMemory m(&v_, 1, 2);
  m.Add(0, Image(1, {{{"hammer", 1.0}}}));
  m.Add(0, Image(2, {{{"mug", 1.0}}}));
  m.Add(0, Image(3, {{{"cup", 1.0}}}));
  ASSERT_EQ(m.Images(0).size(), 2u);
  EXPECT_EQ(m.Images(0).front().stamp_s, 2);
  const Embedding q = v_.Phrase("hammer");
  EXPECT_LT(*m.Similarity(q, 0), 0.5);  // the hammer's image fell out
  m.AddContainer();
  EXPECT_EQ(m.containers(), 2);
  m.Clear();
  EXPECT_TRUE(m.Images(0).empty());
  EXPECT_THROW(SemanticMemory(&v_, 1, 0), std::invalid_argument);
}

TEST_F(SemanticMemoryTest, DirectMatchUsesTheWordsOfTheBestLabels) {
  SemanticMemory m(nullptr, 3, 30);  // no model: direct matching still works
  m.Add(0, Image(0, {{{"teddy_bear", 0.6}, {"ball", 0.3}}, {{"unknown", 0.2}}}));
  m.Add(1, Image(0, {{{"ball", 0.9}}}));
  EXPECT_EQ(m.DirectMatchScore(ParseQuery("a teddy"), 0), 1);
  EXPECT_EQ(m.DirectMatchScore(ParseQuery("a ball"), 0), 0);  // a runner-up does not count
  EXPECT_EQ(m.DirectMatchScore(ParseQuery("a ball"), 1), 1);
  EXPECT_EQ(m.DirectMatchScore(ParseQuery("a toy that is not a ball"), 1), -1);
  EXPECT_FALSE(m.DirectMatchScore(ParseQuery("a ball"), 2));
  EXPECT_TRUE(m.ContainerVector(0).empty());
}

}  // namespace
}  // namespace seekbench::perception
