#include "scenarios/suite.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "core/json.h"
#include "core/yaml_util.h"

namespace seekbench::scenarios {
namespace {
namespace fs = std::filesystem;

std::string FlowYaml(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

// A sweep value as JSON: numbers and booleans bare, anything else a string.
Json JsonValue(const std::string& yaml_text) {
  static const std::regex kNumber(R"(^-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][-+]?[0-9]+)?$)");
  if (std::regex_match(yaml_text, kNumber) || yaml_text == "true" || yaml_text == "false") {
    return Json::parse(yaml_text);
  }
  return yaml_text;
}

// Characters safe in a folder name.
std::string FolderSafe(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
                    c == '.' || c == '=' || c == ',' || c == '+';
    out += ok ? c : '_';
  }
  return out;
}

// A swept value as a variant id writes it: a list without its brackets and spaces ("[a, b]" is
// "a,b", "[]" is "none"), anything else as written; then folder-safe.
std::string IdValue(const std::string& value) {
  if (value.size() < 2 || value.front() != '[' || value.back() != ']') return FolderSafe(value);
  std::string inner;
  for (const char c : value.substr(1, value.size() - 2)) {
    if (c != ' ') inner += c;
  }
  return inner.empty() ? "none" : FolderSafe(inner);
}

std::string LastPart(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

struct Entry {
  std::string file;
  std::vector<std::string> overrides;
  int line;
};

// "file:line: key 'k': " for messages about a node of the suite file.
std::string Where(const std::string& path, const YAML::Node& node, const std::string& key) {
  return path + ":" + std::to_string(node.Mark().line + 1) + ": key '" + key + "': ";
}

}  // namespace

std::string SuiteVariant::ParamsJson() const {
  if (params.empty()) return "";
  Json out = Json::object();
  for (const auto& [key, value] : params) out[key] = JsonValue(value);
  return DumpJson(out);
}

bool IsSuiteFile(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  return root.IsMap() && root["scenarios"];
}

Suite LoadSuite(const std::string& path, const std::vector<std::string>& overrides,
                const ScenarioLoader& load) {
  const YAML::Node root = LoadYamlFile(path);
  YamlMap top(root, path);
  Suite suite;
  suite.source_file = path;
  top.Get("suite", &suite.name);
  if (!std::regex_match(suite.name, std::regex("^[A-Za-z0-9_.-]+$"))) {
    top.Fail("suite", "a suite name of letters, digits, '_', '-' or '.' (it names the folder)");
  }
  const fs::path base = fs::path(path).parent_path();
  std::vector<Entry> entries;
  {
    YAML::Node list;
    top.Get("scenarios", &list);
    if (!list.IsSequence() || list.size() == 0) {
      top.Fail("scenarios", "a non-empty list of scenario files (or {file, overrides} maps)");
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node item = list[i];
      const std::string key = "scenarios[" + std::to_string(i) + "]";
      Entry entry{"", {}, item.Mark().line + 1};
      if (item.IsScalar()) {
        entry.file = item.Scalar();
      } else if (item.IsMap()) {
        YamlMap m(item, path, key);
        m.Get("file", &entry.file);
        const YAML::Node ov = m.raw("overrides");
        m.Child("overrides");
        for (const auto& kv : ov) {
          entry.overrides.push_back(kv.first.Scalar() + "=" + FlowYaml(kv.second));
        }
        m.CheckNoUnknownKeys();
      }
      if (entry.file.empty()) {
        throw ConfigError(Where(path, item, key) + "expected a scenario file name");
      }
      const fs::path file =
          fs::path(entry.file).is_absolute() ? fs::path(entry.file) : base / entry.file;
      if (!fs::is_regular_file(file)) {
        throw ConfigError(Where(path, item, key) + "expected a scenario file that exists, got '" +
                          entry.file + "' (looked for " + file.string() + ")");
      }
      entry.file = file.lexically_normal().string();
      entries.push_back(entry);
    }
  }
  std::vector<std::string> common;
  if (top.Has("seeds")) {
    std::string seeds;
    top.Get("seeds", &seeds);
    ParseSeedRange(seeds, Where(path, top.raw("seeds"), "seeds"));
    common.push_back("seeds=" + seeds);
  }
  if (top.Has("policies")) {
    YAML::Node policies;
    top.Get("policies", &policies);
    common.push_back("policies=" + FlowYaml(policies));
  }
  // The sweep: key -> values, in file order.
  std::vector<std::pair<std::string, std::vector<std::string>>> sweep;
  std::map<std::string, int> sweep_lines;
  {
    const YAML::Node node = top.raw("sweep");
    top.Child("sweep");
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      if (!kv.second.IsSequence() || kv.second.size() == 0) {
        throw ConfigError(Where(path, kv.first, "sweep." + key) +
                          "expected a non-empty list of values");
      }
      std::vector<std::string> values;
      for (const auto& v : kv.second) values.push_back(FlowYaml(v));
      if (std::set<std::string>(values.begin(), values.end()).size() != values.size()) {
        throw ConfigError(Where(path, kv.first, "sweep." + key) + "expected distinct values");
      }
      for (const auto& ov : overrides) {
        if (ov.rfind(key + "=", 0) == 0) {
          throw ConfigError("command line: override '" + ov + "' sets the swept key '" + key +
                            "' of " + path);
        }
      }
      sweep.emplace_back(key, values);
      sweep_lines[key] = kv.first.Mark().line + 1;
      suite.sweep_keys.push_back(key);
    }
  }
  {
    YamlMap ep = top.Child("episode");
    ep.GetInRange("timeout_s", &suite.limits.timeout_s, 1.0, 7.0 * 24 * 3600);
    ep.GetInRange("memory_mb", &suite.limits.memory_mb, 0.0, 1.0e7);
    ep.CheckNoUnknownKeys();
  }
  top.CheckNoUnknownKeys();

  // Every combination of the sweep (the last key varies fastest).
  std::vector<std::vector<std::pair<std::string, std::string>>> points{{}};
  for (const auto& [key, values] : sweep) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& p : points) {
      for (const auto& v : values) {
        auto q = p;
        q.emplace_back(key, v);
        next.push_back(q);
      }
    }
    points = next;
  }
  std::set<std::string> ids;
  for (const Entry& entry : entries) {
    for (const auto& point : points) {
      std::vector<std::string> all = entry.overrides;
      // The suite's seeds and policies, where the entry does not set its own.
      for (const auto& c : common) {
        const std::string key = c.substr(0, c.find('=') + 1);
        const bool own = std::any_of(entry.overrides.begin(), entry.overrides.end(),
                                     [&](const std::string& ov) { return ov.rfind(key, 0) == 0; });
        if (!own) all.push_back(c);
      }
      all.insert(all.end(), overrides.begin(), overrides.end());
      for (const auto& [key, value] : point) all.push_back(key + "=" + value);
      SuiteVariant v;
      try {
        v.scenario = load(entry.file, all);
      } catch (const ConfigError& e) {
        // Name the sweep (or the entry) the bad value came from.
        std::string what = e.what();
        for (const auto& [key, value] : point) {
          if (what.find("'" + key + "'") != std::string::npos) {
            throw ConfigError(path + ":" + std::to_string(sweep_lines[key]) + ": key 'sweep." +
                              key + "' (value " + value + "): " + what);
          }
        }
        throw ConfigError(path + ":" + std::to_string(entry.line) + ": scenario '" + entry.file +
                          "': " + what);
      }
      v.params = point;
      v.id = v.scenario.name;
      for (const auto& [key, value] : point) {
        v.id += "~" + FolderSafe(LastPart(key)) + "=" + IdValue(value);
      }
      if (!ids.insert(v.id).second) {
        throw ConfigError(path + ":" + std::to_string(entry.line) + ": two variants are both '" +
                          v.id + "'; give one scenario another name (overrides: {name: ...})");
      }
      suite.variants.push_back(std::move(v));
    }
  }
  return suite;
}

Suite SuiteOfScenario(Scenario scenario) {
  Suite suite;
  suite.name = scenario.name;
  suite.source_file = scenario.source_file;
  SuiteVariant v;
  v.id = scenario.name;
  v.scenario = std::move(scenario);
  suite.variants.push_back(std::move(v));
  return suite;
}

std::string ResolvedSuiteYaml(const Suite& suite) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "suite" << YAML::Value << suite.name;
  e << YAML::Key << "source_file" << YAML::Value << suite.source_file;
  e << YAML::Key << "episode" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "timeout_s" << YAML::Value << suite.limits.timeout_s << YAML::Key << "memory_mb"
    << YAML::Value << suite.limits.memory_mb << YAML::EndMap;
  e << YAML::Key << "sweep" << YAML::Value << YAML::Flow << suite.sweep_keys;
  e << YAML::Key << "variants" << YAML::Value << YAML::BeginSeq;
  for (const auto& v : suite.variants) {
    e << YAML::BeginMap << YAML::Key << "id" << YAML::Value << v.id;
    e << YAML::Key << "params" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [k, val] : v.params) e << YAML::Key << k << YAML::Value << val;
    e << YAML::EndMap;
    e << YAML::Key << "scenario" << YAML::Value << YAML::Load(ResolvedYaml(v.scenario));
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace seekbench::scenarios
