#pragma once
// Fakes for the agent's tests: privileged oracles.

#include <cstdlib>
#include <optional>
#include <string>

#include "planning/privileged.h"

namespace seekbench::planning::testing {

// An oracle that names one table for every request.
class FixedOracle : public Privileged {
 public:
  explicit FixedOracle(int table) : table_(table) {}
  std::optional<int> TargetTable(const std::string&) const override { return table_; }

 private:
  int table_;
};

// An oracle no honest policy may reach: the process aborts when it is asked.
class AbortingOracle : public Privileged {
 public:
  std::optional<int> TargetTable(const std::string&) const override { std::abort(); }
};

}  // namespace seekbench::planning::testing
