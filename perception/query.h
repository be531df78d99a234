#pragma once
/// Query understanding (thesis ch. 5): requests in plain English ("bring me the cup", "find
/// something to drink water", "get me a toy that is not a ball", "an instrument with no
/// strings") reduced by a small rule-based parser to positive and negative key words. The
/// query's semantic vector is the sum of the positive words' vectors minus the negative ones'
/// (ch. 5 sec. III-C); the direct-match baseline scores +1 per positive word present and -1 per
/// negative word present (ch. 5 sec. IV).

#include <string>
#include <string_view>
#include <vector>

#include "perception/word_vectors.h"

namespace seekbench::perception {

struct ParsedQuery {
  std::string text;
  std::vector<std::string> positive;  // key words, in the order asked
  std::vector<std::string> negative;  // key words under a negation ("not", "no", "without", ...)
  std::vector<std::string> dropped;   // articles, pronouns, prepositions, request verbs, cues
  bool empty() const { return positive.empty() && negative.empty(); }
};

/// Lower-cases and splits `request`; drops stop words (articles, pronouns, prepositions,
/// auxiliaries, request verbs such as bring, get, find, fetch, look for); a negation cue (not,
/// no, without, except, never, non, "other than", -n't) makes the key words after it negative
/// until "and", "but" or punctuation ends its scope ("or" and "nor" continue it).
ParsedQuery ParseQuery(std::string_view request);

/// The normalized sum of the positive words' unit vectors minus the negative ones'; the
/// words out of the vocabulary are listed in `unknown`. Empty if no positive word is known
/// (a query of negations alone names nothing to look for).
Embedding QueryVector(const ParsedQuery& query, const WordVectors& words);

/// +1 for each positive word among `words`, -1 for each negative word among them.
int DirectMatch(const ParsedQuery& query, const std::vector<std::string>& words);

}  // namespace seekbench::perception
