#include "scenarios/scenario.h"

#include <algorithm>
#include <cstdio>
#include <regex>

#include "core/rng.h"
#include "core/yaml_util.h"

namespace seekbench::scenarios {
namespace {

void CheckName(YamlMap* m, const std::string& key, const std::string& value,
               const std::vector<std::string>& known) {
  if (std::find(known.begin(), known.end(), value) != known.end()) return;
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  m->Fail(key, "one of {" + list + "}, got '" + value + "'");
}

// Files written before the perception section nested its parts (stored results, older
// scenarios) name six keys flat; they are read where they live now. The resolved YAML writes
// only the nested names.
void UpgradeLegacyKeys(YAML::Node* root) {
  YAML::Node perception = (*root)["perception"];
  if (!perception || !perception.IsMap()) return;
  const std::pair<const char*, const char*> kMoved[] = {
      {"plane_inlier_m", "tabletop"},      {"cluster_tolerance_m", "tabletop"},
      {"min_cluster_points", "tabletop"},  {"geometry_weight", "recognizer"},
      {"appearance_weight", "recognizer"}, {"top_k", "recognizer"}};
  for (const auto& [key, section] : kMoved) {
    if (!perception[key]) continue;
    YAML::Node nested = perception[section];
    if (nested && !nested.IsMap()) continue;  // the strict reader says what is wrong
    if (!nested || !nested[key]) perception[section][key] = perception[key];
    perception.remove(key);
  }
}

// Reads `key` as a seed range into *range when present; errors name file, line and key.
void ReadSeedRange(YamlMap* top, const char* key, SeedRange* range) {
  if (!top->Has(key)) return;
  std::string text;
  top->Get(key, &text);
  *range = ParseSeedRange(text, top->Where(key));
}

}  // namespace

SeedRange ParseSeedRange(const std::string& text, const std::string& where) {
  static const std::regex kRange(R"(^\s*(\d+)\s*\.\.\s*(\d+)\s*$)"), kOne(R"(^\s*(\d+)\s*$)");
  std::smatch m;
  SeedRange r;
  try {
    if (std::regex_match(text, m, kRange)) {
      r.first = std::stoll(m[1]);
      r.last = std::stoll(m[2]);
    } else if (std::regex_match(text, m, kOne)) {
      r.first = r.last = std::stoll(m[1]);
    } else {
      throw ConfigError(where + ": expected a seed range like 0..9 or a seed like 7, got '" + text +
                        "'");
    }
  } catch (const std::out_of_range&) {
    throw ConfigError(where + ": seed out of range in '" + text + "'");
  }
  if (r.last < r.first) throw ConfigError(where + ": empty seed range '" + text + "'");
  return r;
}

const EnumNames<DepthNoise>& DepthNoiseNames() {
  static const EnumNames<DepthNoise> kNames = {{"kinect", DepthNoise::kKinect},
                                               {"none", DepthNoise::kNone}};
  return kNames;
}

const EnumNames<robots::ArmKind>& ArmKindNames() {
  static const EnumNames<robots::ArmKind> kNames = [] {
    EnumNames<robots::ArmKind> names;
    for (auto kind : {robots::ArmKind::k4Dof, robots::ArmKind::k5Dof, robots::ArmKind::k7Dof}) {
      names.emplace_back(robots::ArmKindName(kind), kind);
    }
    return names;
  }();
  return kNames;
}

const EnumNames<PriorMapKind>& PriorMapKindNames() {
  static const EnumNames<PriorMapKind> kNames = {
      {"rooms_and_tables", PriorMapKind::kRoomsAndTables},
      {"rooms", PriorMapKind::kRooms},
      {"none", PriorMapKind::kNone}};
  return kNames;
}

const EnumNames<Task>& TaskNames() {
  static const EnumNames<Task> kNames = {
      {"find", Task::kFind}, {"deliver", Task::kDeliver}, {"rank", Task::kRank}};
  return kNames;
}

const EnumNames<QueryStart>& QueryStartNames() {
  static const EnumNames<QueryStart> kNames = {{"random", QueryStart::kRandom},
                                               {"home", QueryStart::kHome},
                                               {"continue", QueryStart::kContinue}};
  return kNames;
}

const EnumNames<Targets>& TargetsNames() {
  static const EnumNames<Targets> kNames = {{"any", Targets::kAny},
                                            {"graspable", Targets::kGraspable}};
  return kNames;
}

const EnumNames<Wording>& WordingNames() {
  static const EnumNames<Wording> kNames = {
      {"label", Wording::kLabel}, {"synonym", Wording::kSynonym}, {"mixed", Wording::kMixed}};
  return kNames;
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides,
                      const LoadOptions& options) {
  YAML::Node root = LoadYamlFile(path);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // Checked before anything indexes it: yaml-cpp turns a list indexed by a key into a map.
  if (!root.IsMap()) {
    throw ConfigError(path + ":1: expected a map of keys at the top (name: ..., scene: ...), not " +
                      (root.IsSequence() ? "a list" : "a single value"));
  }
  ApplyOverrides(&root, overrides);
  UpgradeLegacyKeys(&root);
  YamlMap top(root, path, "", overrides);
  Scenario s;
  s.source_file = path;
  top.Get("name", &s.name);
  if (s.name.empty()) top.Fail("name", "a non-empty scenario name");
  if (!std::regex_match(s.name, std::regex("^[A-Za-z0-9_.-]+$"))) {
    top.Fail("name", "letters, digits, '_', '-' or '.' only (it names the output folder)");
  }
  ParamReader reader(&top);
  s.Serialize(&reader);
  if (top.Has("policies")) {
    const YAML::Node list = top.raw("policies");
    s.policies.clear();
    if (list.IsScalar()) {
      // "random,tsp" from the command line.
      std::string text = list.Scalar();
      for (std::size_t a = 0; a <= text.size();) {
        const std::size_t b = std::min(text.find(',', a), text.size());
        if (b > a) s.policies.push_back(text.substr(a, b - a));
        a = b + 1;
      }
      top.Get("policies", &text);
    } else {
      top.Get("policies", &s.policies);
    }
    if (s.policies.empty()) top.Fail("policies", "a non-empty list of policy names");
    for (const auto& p : s.policies) CheckName(&top, "policies", p, options.known_policies);
  }
  if (s.prior_map != PriorMapKind::kRoomsAndTables &&
      std::find(s.policies.begin(), s.policies.end(), "ground_truth") != s.policies.end()) {
    top.Fail(top.Has("policies") ? "policies" : "prior_map",
             "no ground_truth policy with prior_map: " +
                 std::string(EnumName(s.prior_map, PriorMapKindNames())) +
                 " (it names a table of the prior map, which has none); list the policies");
  }
  ReadSeedRange(&top, "seeds", &s.seeds);
  ReadSeedRange(&top, "training_seeds", &s.training_seeds);
  if (s.training_seeds.first < 100) {
    top.Fail("training_seeds", "seeds of 100 and up (0..99 are evaluation seeds)");
  }
  const bool inside =
      s.seeds.first >= s.training_seeds.first && s.seeds.last <= s.training_seeds.last;
  const bool outside =
      s.seeds.last < s.training_seeds.first || s.seeds.first > s.training_seeds.last;
  if (!inside && !outside) {
    top.Fail(top.Has("training_seeds") ? "training_seeds" : "seeds",
             "seeds all inside the training seeds " + s.training_seeds.Text() +
                 " (a training run) or all outside them (an evaluation run)");
  }
  top.CheckNoUnknownKeys();
  return s;
}

std::string ResolvedYaml(const Scenario& s) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << s.name;
  Scenario copy = s;  // the archive's visits take pointers
  ParamWriter writer(&e);
  copy.Serialize(&writer);
  e << YAML::Key << "policies" << YAML::Value << YAML::Flow << s.policies;
  e << YAML::Key << "seeds" << YAML::Value << s.seeds.Text();
  e << YAML::Key << "training_seeds" << YAML::Value << s.training_seeds.Text();
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::string ScenarioHash(const Scenario& s) {
  Scenario copy = s;
  copy.seeds = SeedRange{};
  copy.training_seeds = Scenario{}.training_seeds;
  copy.policies.clear();
  const std::string yaml = ResolvedYaml(copy);
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx",
                static_cast<unsigned long long>(Fnv1a64(yaml.data(), yaml.size())));
  return buf;
}

}  // namespace seekbench::scenarios
