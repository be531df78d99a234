#pragma once
/// How queries ended, per policy: the success rate and each failure reason's share (not_found,
/// wrong_object, timeout ...), so a policy's misses can be told apart from perception's; and how
/// verification decided the visits of the target's table.

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "eval/store/result.h"

namespace seekbench::eval {

/// One policy's outcomes over a set of rows.
struct Outcomes {
  int queries{0};
  int successes{0};
  std::map<std::string, int> failures;  // failure reason -> queries
};
/// Per policy, in the order the policies first appear in `rows`.
std::vector<std::pair<std::string, Outcomes>> OutcomesByPolicy(const std::vector<ResultRow>& rows);

/// The "Outcomes" section: a table of policies x (success [95% Wilson], each failure reason's
/// count and share); "None." without rows.
void WriteOutcomes(std::ostream& os, const std::vector<ResultRow>& rows);

/// One policy's verification (perception/verification.h) over a set of rows.
struct VerificationOutcomes {
  int queries{0}, visits{0}, views{0};
  double seconds{0};
  std::map<std::string, int> decisions;  // verdict at the target's table ("" not decided)
};
std::vector<std::pair<std::string, VerificationOutcomes>> VerificationByPolicy(
    const std::vector<ResultRow>& rows);

/// The "Verification" section: per policy, views and sim seconds per table visit, and how the
/// visits of the target's table were decided (found, absent, undecided, never decided).
void WriteVerification(std::ostream& os, const std::vector<ResultRow>& rows);

}  // namespace seekbench::eval
