#include "perception/query.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace seekbench::perception {
namespace {

bool IsStopWord(const std::string& w) {
  static const std::set<std::string> kStop = {
      // articles, determiners, quantifiers
      "a", "an", "the", "some", "any", "this", "that", "these", "those", "another", "each", "every",
      "all", "please", "kindly", "just", "also", "too", "very", "there", "here",
      // pronouns
      "i", "me", "my", "mine", "myself", "you", "your", "yours", "we", "us", "our", "he", "him",
      "his", "she", "her", "it", "its", "they", "them", "their", "something", "anything", "someone",
      "one", "ones", "thing", "things", "which", "who", "what", "whom", "whose", "where",
      // prepositions and conjunctions that carry no object
      "to", "for", "of", "in", "on", "at", "from", "by", "with", "into", "onto", "near", "under",
      "over", "up", "down", "out", "off", "about", "as", "than", "then", "so", "if",
      // auxiliaries and modals
      "is", "are", "was", "were", "be", "been", "being", "am", "do", "does", "did", "has", "have",
      "had", "can", "could", "would", "will", "shall", "should", "may", "might", "must", "let's",
      "i'd", "i'm", "it's", "that's",
      // request verbs
      "bring", "get", "give", "find", "fetch", "look", "looking", "search", "locate", "grab",
      "take", "show", "need", "want", "like", "go", "pick", "hand", "seek", "carry", "deliver",
      "where's", "use", "used"};
  return kStop.count(w) > 0;
}

bool IsNegationCue(const std::string& w) {
  static const std::set<std::string> kCues = {"not",   "no",  "without",   "except",
                                              "never", "non", "excluding", "none"};
  if (kCues.count(w)) return true;
  return w.size() > 3 && w.compare(w.size() - 3, 3, "n't") == 0;  // isn't, doesn't, don't
}

// Words and the punctuation that ends a negation's scope (as ",").
std::vector<std::string> Tokens(std::string_view text) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) out.push_back(cur), cur.clear();
  };
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '\'') {
      cur.push_back(static_cast<char>(std::tolower(u)));
    } else {
      flush();
      if (c == ',' || c == ';' || c == '.' || c == '!' || c == '?' || c == ':') out.push_back(",");
    }
  }
  flush();
  return out;
}

}  // namespace

ParsedQuery ParseQuery(std::string_view request) {
  ParsedQuery q;
  q.text = std::string(request);
  const std::vector<std::string> tokens = Tokens(request);
  bool negated = false;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& w = tokens[i];
    if (w == "," || w == "and" || w == "but") {
      negated = false;
      if (w != ",") q.dropped.push_back(w);
      continue;
    }
    if (w == "or" || w == "nor") {
      q.dropped.push_back(w);
      continue;
    }
    if (IsNegationCue(w) || (w == "other" && i + 1 < tokens.size() && tokens[i + 1] == "than")) {
      negated = true;
      q.dropped.push_back(w);
      continue;
    }
    // "can" is a modal ("can you bring...") or an object ("a can of soda", "soup can").
    const bool modal_can =
        w == "can" && (i == 0 || (i + 1 < tokens.size() &&
                                  (tokens[i + 1] == "you" || tokens[i + 1] == "i" ||
                                   tokens[i + 1] == "we" || tokens[i + 1] == "someone")));
    if (w == "can" && !modal_can) {
      (negated ? q.negative : q.positive).push_back(w);
      continue;
    }
    if (IsStopWord(w)) {
      q.dropped.push_back(w);
      continue;
    }
    (negated ? q.negative : q.positive).push_back(w);
  }
  return q;
}

Embedding QueryVector(const ParsedQuery& query, const WordVectors& words) {
  Embedding e;
  Eigen::VectorXf sum = Eigen::VectorXf::Zero(words.dimensions());
  bool positive_known = false;
  for (const auto* list : {&query.positive, &query.negative}) {
    const float sign = list == &query.positive ? 1.0f : -1.0f;
    for (const auto& w : *list) {
      if (const auto v = words.Vector(w)) {
        sum += sign * *v;
        e.known.push_back(w);
        positive_known = positive_known || sign > 0;
      } else {
        e.unknown.push_back(w);
      }
    }
  }
  if (positive_known && sum.norm() > 1e-6f) e.vector = sum.normalized();
  return e;
}

int DirectMatch(const ParsedQuery& query, const std::vector<std::string>& words) {
  auto has = [&](const std::string& w) {
    return std::find(words.begin(), words.end(), w) != words.end();
  };
  int score = 0;
  for (const auto& w : query.positive) score += has(w) ? 1 : 0;
  for (const auto& w : query.negative) score -= has(w) ? 1 : 0;
  return score;
}

}  // namespace seekbench::perception
