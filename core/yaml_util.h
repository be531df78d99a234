#pragma once
/// Strict YAML binding: every key read is recorded, unknown keys are errors, and every error
/// names the file, the line and the dotted key and says what was expected.

#include <yaml-cpp/yaml.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"

namespace seekbench {

class YamlMap {
 public:
  /// `node` must be a map (or null, read as empty). `file` is used in messages; `prefix` is
  /// the dotted path of this map ("" at the top). `overrides` are the "key=value" overrides
  /// ApplyOverrides applied to it: an error about a key one of them set names the override.
  YamlMap(YAML::Node node, std::string file, std::string prefix = "",
          std::vector<std::string> overrides = {});

  bool Has(const std::string& key) const;
  /// Reads `key` into `*value` if present (the default stays otherwise).
  /// @throws ConfigError if the value does not convert to T.
  template <class T>
  void Get(const std::string& key, T* value);
  /// Reads `key` and checks lo <= value <= hi.
  template <class T>
  void GetInRange(const std::string& key, T* value, T lo, T hi);
  /// Reads `key` and checks it is one of `allowed`.
  void GetOneOf(const std::string& key, std::string* value,
                const std::vector<std::string>& allowed);
  /// The nested map at `key` (empty if absent).
  YamlMap Child(const std::string& key);
  /// @throws ConfigError naming the first key that was never read.
  void CheckNoUnknownKeys() const;
  /// @throws ConfigError "file:line: key 'a.b': expected ..., got '...'".
  [[noreturn]] void Fail(const std::string& key, const std::string& expected) const;
  /// Where `key` was set, for a message: "file:line: key 'a.b'", or "command line: override
  /// 'a.b=3' (on file): key 'a.b'" for a key an override set.
  std::string Where(const std::string& key) const;

  const std::string& file() const { return file_; }
  YAML::Node raw(const std::string& key) const { return node_[key]; }

 private:
  std::string Dotted(const std::string& key) const;
  int LineOf(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::shared_ptr<const std::vector<std::string>> overrides_;
  std::set<std::string> read_;
};

/// Loads a YAML file. @throws ConfigError for a missing file or a syntax error (with line).
YAML::Node LoadYamlFile(const std::string& path);

/// Applies "a.b.c=value" overrides to `root`, creating maps as needed; the value is parsed
/// as YAML (so "[1,2]" is a list). @throws ConfigError for a malformed override.
void ApplyOverrides(YAML::Node* root, const std::vector<std::string>& overrides);

template <class T>
void YamlMap::Get(const std::string& key, T* value) {
  read_.insert(key);
  const YAML::Node n = node_[key];
  if (!n || n.IsNull()) return;
  try {
    *value = n.as<T>();
  } catch (const YAML::Exception&) {
    Fail(key, std::is_same_v<T, bool>       ? "true or false"
              : std::is_integral_v<T>       ? "an integer"
              : std::is_floating_point_v<T> ? "a number"
                                            : "a value of the right type");
  }
}

template <class T>
void YamlMap::GetInRange(const std::string& key, T* value, T lo, T hi) {
  Get(key, value);
  if (*value < lo || *value > hi) {
    Fail(key, "a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
}

}  // namespace seekbench
