#pragma once
/// Errors for misuse and bad input. Outcomes (a plan that failed, an object not found) are
/// values, not exceptions.

#include <stdexcept>
#include <string>

namespace seekbench {

/// Bad input from a user-facing file or argument. The message names the file, line, key and
/// what was expected, e.g. "scenarios/x.yaml:4: key 'seeds': expected a range like 0..9".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws std::logic_error with `message` unless `condition` holds (always on).
#define SEEKBENCH_DEMAND(condition, message)                                                 \
  do {                                                                                       \
    if (!(condition))                                                                        \
      throw std::logic_error(std::string(__FILE__) + ":" + std::to_string(__LINE__) + ": " + \
                             (message));                                                     \
  } while (0)

}  // namespace seekbench
