#include "perception/query.h"

#include <gtest/gtest.h>

namespace seekbench::perception {
namespace {

using Words = std::vector<std::string>;

TEST(QueryTest, RequestVerbsArticlesPronounsAndPrepositionsAreDropped) {
  EXPECT_EQ(ParseQuery("bring me the cup").positive, Words{"cup"});
  EXPECT_EQ(ParseQuery("Bring me the cup, please!").positive, Words{"cup"});
  EXPECT_EQ(ParseQuery("could you fetch my coffee mug").positive, (Words{"coffee", "mug"}));
  EXPECT_EQ(ParseQuery("find something to drink water").positive, (Words{"drink", "water"}));
  EXPECT_EQ(ParseQuery("look for a plush").positive, Words{"plush"});
  EXPECT_EQ(ParseQuery("where is the cereal box?").positive, (Words{"cereal", "box"}));
  EXPECT_EQ(ParseQuery("cereal_box").positive, (Words{"cereal", "box"}));
  // "can": a modal before a pronoun or first, else an object.
  EXPECT_EQ(ParseQuery("can you bring me the soup can").positive, (Words{"soup", "can"}));
  EXPECT_EQ(ParseQuery("a can of soda").positive, (Words{"can", "soda"}));
  EXPECT_TRUE(ParseQuery("bring me the cup").negative.empty());
  EXPECT_TRUE(ParseQuery("").empty());
  EXPECT_TRUE(ParseQuery("bring me it, please").empty());
}

TEST(QueryTest, NegationsMakeTheWordsAfterThemNegativeUntilTheClauseEnds) {
  const ParsedQuery toy = ParseQuery("get me a toy that is not a ball");
  EXPECT_EQ(toy.positive, Words{"toy"});
  EXPECT_EQ(toy.negative, Words{"ball"});
  const ParsedQuery instrument = ParseQuery("an instrument with no strings");
  EXPECT_EQ(instrument.positive, Words{"instrument"});
  EXPECT_EQ(instrument.negative, Words{"strings"});
  EXPECT_EQ(ParseQuery("a drink without milk").negative, Words{"milk"});
  EXPECT_EQ(ParseQuery("any toy other than the ball").negative, Words{"ball"});
  EXPECT_EQ(ParseQuery("a toy that isn't a ball").negative, Words{"ball"});
  EXPECT_EQ(ParseQuery("a mug, not red or blue").negative, (Words{"red", "blue"}));
  // "and", "but" and punctuation end the scope.
  const ParsedQuery scoped = ParseQuery("not the ball but the car");
  EXPECT_EQ(scoped.negative, Words{"ball"});
  EXPECT_EQ(scoped.positive, Words{"car"});
  const ParsedQuery comma = ParseQuery("no ball, a doll");
  EXPECT_EQ(comma.negative, Words{"ball"});
  EXPECT_EQ(comma.positive, Words{"doll"});
}

TEST(QueryTest, DirectMatchCountsPositiveWordsAndSubtractsNegativeOnes) {
  const ParsedQuery q = ParseQuery("a toy car that is not a ball");
  EXPECT_EQ(DirectMatch(q, {"toy", "car"}), 2);
  EXPECT_EQ(DirectMatch(q, {"toy", "ball"}), 0);
  EXPECT_EQ(DirectMatch(q, {"ball"}), -1);
  EXPECT_EQ(DirectMatch(q, {}), 0);
}

TEST(QueryTest, TheQueryVectorSubtractsNegativeWords) {
  const WordVectors v = WordVectors::Open(SEEKBENCH_TEST_WORD_VECTORS);
  const Embedding toy = QueryVector(ParseQuery("a toy"), v);
  const Embedding not_ball = QueryVector(ParseQuery("a toy that is not a ball"), v);
  ASSERT_FALSE(toy.empty());
  ASSERT_FALSE(not_ball.empty());
  const Embedding ball = v.Phrase("ball");
  EXPECT_LT(*Similarity(not_ball, ball), *Similarity(toy, ball));
  const Eigen::VectorXf expected = (*v.Vector("toy") - *v.Vector("ball")).normalized();
  EXPECT_NEAR((not_ball.vector - expected).norm(), 0.0, 1e-5);
  // Unknown words are reported; a query of unknown words or of negations alone is empty.
  const Embedding unknown = QueryVector(ParseQuery("bring me the zxqv"), v);
  EXPECT_TRUE(unknown.empty());
  EXPECT_EQ(unknown.unknown, Words{"zxqv"});
  EXPECT_TRUE(QueryVector(ParseQuery("not a ball"), v).empty());
  EXPECT_TRUE(QueryVector(ParseQuery(""), v).empty());
}

}  // namespace
}  // namespace seekbench::perception
