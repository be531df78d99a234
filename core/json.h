#pragma once
/// The few JSON pieces the project writes by hand (its outputs are flat objects and arrays).

#include <optional>
#include <string>

namespace seekbench {

/// `text` as a JSON string literal (quotes, backslashes and control characters escaped).
std::string JsonString(const std::string& text);
/// The shortest round-trip form of `value`; "null" when it is not finite.
std::string JsonNumber(double value);
/// "null" for no value.
std::string JsonNumber(const std::optional<double>& value);

}  // namespace seekbench
