#include "core/yaml_util.h"

#include <filesystem>
#include <sstream>

namespace seekbench {

YamlMap::YamlMap(YAML::Node node, std::string file, std::string prefix,
                 std::vector<std::string> overrides)
    : node_(node),
      file_(std::move(file)),
      prefix_(std::move(prefix)),
      overrides_(std::make_shared<const std::vector<std::string>>(std::move(overrides))) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    std::ostringstream os;
    os << file_ << ":" << node_.Mark().line + 1 << ": key '"
       << (prefix_.empty() ? "<top>" : prefix_) << "': expected a map of keys";
    throw ConfigError(os.str());
  }
}

bool YamlMap::Has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

std::string YamlMap::Dotted(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

int YamlMap::LineOf(const std::string& key) const {
  if (node_ && node_.IsMap()) {
    for (const auto& kv : node_) {
      if (kv.first.Scalar() != key) continue;
      // A key moved in by an upgrade of older keys has no place in the file; its value has.
      const int line = kv.first.Mark().line >= 0 ? kv.first.Mark().line : kv.second.Mark().line;
      if (line >= 0) return line + 1;
    }
    if (node_.Mark().line >= 0) return node_.Mark().line + 1;
  }
  return 0;
}

std::string YamlMap::Where(const std::string& key) const {
  const std::string dotted = Dotted(key);
  for (const std::string& ov : *overrides_) {
    const std::string set = ov.substr(0, ov.find('='));
    if (set == dotted || set.rfind(dotted + ".", 0) == 0) {
      return "command line: override '" + ov + "' (on " + file_ + "): key '" + dotted + "'";
    }
  }
  const int line = LineOf(key);
  return file_ + (line > 0 ? ":" + std::to_string(line) : "") + ": key '" + dotted + "'";
}

void YamlMap::Fail(const std::string& key, const std::string& expected) const {
  std::ostringstream os;
  os << Where(key) << ": expected " << expected;
  const YAML::Node n = node_ && node_.IsMap() ? node_[key] : YAML::Node();
  if (n && n.IsScalar()) os << ", got '" << n.Scalar() << "'";
  throw ConfigError(os.str());
}

void YamlMap::GetOneOf(const std::string& key, std::string* value,
                       const std::vector<std::string>& allowed) {
  Get(key, value);
  for (const auto& a : allowed) {
    if (*value == a) return;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  Fail(key, "one of {" + list + "}");
}

YamlMap YamlMap::Child(const std::string& key) {
  read_.insert(key);
  const YAML::Node n = node_ && node_.IsMap() ? node_[key] : YAML::Node();
  if (n && !n.IsNull() && !n.IsMap()) Fail(key, "a map of keys");
  YamlMap child(n ? n : YAML::Node(), file_, Dotted(key));
  child.overrides_ = overrides_;
  return child;
}

void YamlMap::CheckNoUnknownKeys() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!read_.count(key)) {
      std::ostringstream os;
      os << Where(key) << ": unknown key";
      std::string known;
      for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
      if (!known.empty()) os << " (expected one of: " << known << ")";
      throw ConfigError(os.str());
    }
  }
}

YAML::Node LoadYamlFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw ConfigError(path + ": no such file");
  }
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) +
                      ": YAML syntax error: " + e.msg);
  }
}

void ApplyOverrides(YAML::Node* root, const std::vector<std::string>& overrides) {
  for (const auto& ov : overrides) {
    const auto eq = ov.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ConfigError("command line: override '" + ov + "': expected key=value");
    }
    const std::string key = ov.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(ov.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ConfigError("command line: override '" + key + "': value is not valid YAML: " + e.msg);
    }
    // Walk the dotted path. yaml-cpp nodes are handles, so assigning through `cur` edits root.
    std::vector<std::string> parts;
    std::stringstream ss(key);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    if (!root->IsMap() && !root->IsNull())
      throw ConfigError("command line: the scenario is not a map");
    std::vector<YAML::Node> chain{*root};
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node next = chain.back()[parts[i]];
      if (next && !next.IsMap() && !next.IsNull()) {
        throw ConfigError("command line: override '" + key + "': '" + parts[i] + "' is not a map");
      }
      chain.push_back(next);
    }
    chain.back()[parts.back()] = value;
  }
}

}  // namespace seekbench
