#pragma once
/// One source for every parameter: a params struct declares each field once, with its key and
/// its range, in `template <class Archive> void Serialize(Archive* a)`. ParamReader reads it
/// from strict YAML (unknown keys, wrong types and out-of-range values name file, line and
/// key); ParamWriter writes it as the resolved YAML saved beside results, over which the
/// scenario hash is taken. So a field is set, recorded and hashed in one place.
///
///   struct CameraConfig {
///     int width{640};
///     DepthNoise depth_noise{DepthNoise::kKinect};
///     template <class Archive> void Serialize(Archive* a) {
///       a->Visit("width", &width, 32, 1920);
///       a->VisitEnum("depth_noise", &depth_noise, DepthNoiseNames());
///     }
///   };

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/yaml_util.h"

namespace seekbench {

/// The names of an enum's values, in the order they are documented.
template <class E>
using EnumNames = std::vector<std::pair<const char*, E>>;

/// The name of `value`. @throws std::logic_error for a value the table lacks.
template <class E>
const char* EnumName(E value, const EnumNames<E>& names) {
  for (const auto& [name, v] : names) {
    if (v == value) return name;
  }
  throw std::logic_error("an enum value without a name");
}

/// "a, b, c": the names, for messages.
template <class E>
std::string EnumList(const EnumNames<E>& names) {
  std::string list;
  for (const auto& [name, v] : names) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

/// Reads a params struct from a YAML map, strictly.
class ParamReader {
 public:
  static constexpr bool kReading = true;
  explicit ParamReader(YamlMap* map) : map_(map) {}

  /// A value of any type yaml-cpp converts (bool, numbers, strings, lists of them).
  template <class T>
  void Visit(const char* key, T* value) {
    map_->Get(key, value);
  }
  /// A number within [lo, hi].
  template <class T>
  void Visit(const char* key, T* value, T lo, T hi) {
    map_->GetInRange(key, value, lo, hi);
  }
  /// A string from a fixed set (names that live in another module's registry).
  void VisitOneOf(const char* key, std::string* value, const std::vector<std::string>& allowed) {
    map_->GetOneOf(key, value, allowed);
  }
  template <class E>
  void VisitEnum(const char* key, E* value, const EnumNames<E>& names) {
    if (!map_->Has(key)) return;
    std::string text;
    map_->Get(key, &text);
    for (const auto& [name, v] : names) {
      if (text == name) {
        *value = v;
        return;
      }
    }
    map_->Fail(key, "one of {" + EnumList(names) + "}");
  }
  /// A list of distinct enum values.
  template <class E>
  void VisitEnumList(const char* key, std::vector<E>* values, const EnumNames<E>& names) {
    if (!map_->Has(key)) return;
    std::vector<std::string> texts;
    map_->Get(key, &texts);
    std::vector<E> out;
    for (const std::string& text : texts) {
      const auto it =
          std::find_if(names.begin(), names.end(), [&](const auto& n) { return text == n.first; });
      if (it == names.end() || std::find(out.begin(), out.end(), it->second) != out.end()) {
        map_->Fail(key, "a list of distinct values from {" + EnumList(names) + "}");
      }
      out.push_back(it->second);
    }
    *values = std::move(out);
  }
  /// A nested params struct under `key`; its unknown keys are errors too.
  template <class S>
  void Section(const char* key, S* section) {
    YamlMap child = map_->Child(key);
    ParamReader reader(&child);
    section->Serialize(&reader);
    child.CheckNoUnknownKeys();
  }
  /// A check across fields: fails naming `key` unless `ok`.
  void Require(bool ok, const char* key, const std::string& expected) {
    if (!ok) map_->Fail(key, expected);
  }
  bool Has(const char* key) const { return map_->Has(key); }

 private:
  YamlMap* map_;
};

/// Writes a params struct as a YAML map (every field, in declaration order).
class ParamWriter {
 public:
  static constexpr bool kReading = false;
  explicit ParamWriter(YAML::Emitter* e) : e_(e) {}

  template <class T>
  void Visit(const char* key, T* value) {
    Emit(key, *value);
  }
  template <class T>
  void Visit(const char* key, T* value, T, T) {
    Emit(key, *value);
  }
  void VisitOneOf(const char* key, std::string* value, const std::vector<std::string>&) {
    Emit(key, *value);
  }
  template <class E>
  void VisitEnum(const char* key, E* value, const EnumNames<E>& names) {
    Emit(key, std::string(EnumName(*value, names)));
  }
  template <class E>
  void VisitEnumList(const char* key, std::vector<E>* values, const EnumNames<E>& names) {
    std::vector<std::string> texts;
    for (E v : *values) texts.emplace_back(EnumName(v, names));
    Emit(key, texts);
  }
  template <class S>
  void Section(const char* key, S* section) {
    *e_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    section->Serialize(this);
    *e_ << YAML::EndMap;
  }
  void Require(bool, const char*, const std::string&) {}
  bool Has(const char*) const { return true; }

 private:
  template <class T>
  struct IsVector : std::false_type {};
  template <class T>
  struct IsVector<std::vector<T>> : std::true_type {};

  template <class T>
  void Emit(const char* key, const T& value) {
    *e_ << YAML::Key << key << YAML::Value;
    if constexpr (IsVector<T>::value) {
      *e_ << YAML::Flow << value;
    } else {
      *e_ << value;
    }
  }
  YAML::Emitter* e_;
};

}  // namespace seekbench
