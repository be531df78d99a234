#pragma once
// Result rows for the evaluator's tests: one builder; each test sets what it is about.

#include <optional>
#include <string>

#include "eval/store/result.h"

namespace seekbench::eval::testing {

// A failed (not_found) row of variant "v" in suite "smoke", code "c1".
class TestRow {
 public:
  TestRow(const std::string& policy, long long seed, int query_index = 0) {
    row_.suite = "smoke";
    row_.variant = "v";
    row_.code_version = "c1";
    row_.policy = policy;
    row_.seed = seed;
    row_.query_index = query_index;
    row_.status = RowStatus::kFailure;
    row_.failure_reason = "not_found";
  }
  // Found, reaching the right table after `time_s` (none: no time recorded).
  TestRow& Success(std::optional<double> time_s = std::nullopt) {
    row_.status = RowStatus::kSuccess;
    row_.failure_reason.clear();
    row_.time_to_container_s = time_s;
    return *this;
  }
  TestRow& Time(std::optional<double> time_s) {
    row_.time_to_container_s = time_s;
    return *this;
  }
  TestRow& FirstCorrect(bool first = true) {
    row_.first_correct = first;
    return *this;
  }
  TestRow& Path(double m) {
    row_.path_length_m = m;
    return *this;
  }
  TestRow& Trajectory(const std::string& hash) {
    row_.trajectory_hash = hash;
    return *this;
  }
  operator ResultRow() const { return row_; }  // NOLINT: a builder converts implicitly

 private:
  ResultRow row_;
};

}  // namespace seekbench::eval::testing
