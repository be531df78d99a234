#include "scenes/home_prior.h"

#include <algorithm>
#include <stdexcept>

#include "core/yaml_util.h"
#include "scenes/catalog.h"

#ifndef SEEKBENCH_SCENES_DATA_DIR
#error "SEEKBENCH_SCENES_DATA_DIR must be defined by the build"
#endif

namespace seekbench::scenes {
namespace {

std::pair<double, double> ReadRange(YamlMap* m, const std::string& key, double lo, double hi) {
  std::vector<double> v;
  m->Get(key, &v);
  if (v.size() != 2 || v[0] > v[1] || v[0] < lo || v[1] > hi) {
    m->Fail(key,
            "[min, max] with " + std::to_string(lo) + " <= min <= max <= " + std::to_string(hi));
  }
  return {v[0], v[1]};
}

std::map<std::string, SizeRange> ReadKinds(YamlMap* top, const std::string& key) {
  std::map<std::string, SizeRange> out;
  const YAML::Node n = top->raw(key);
  YamlMap kinds = top->Child(key);
  if (!n || !n.IsMap() || n.size() == 0) top->Fail(key, "a map of kinds");
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    YamlMap k = kinds.Child(name);
    SizeRange r;
    r.length_m = ReadRange(&k, "length", 0.2, 4.0);
    r.width_m = ReadRange(&k, "width", 0.2, 4.0);
    r.height_m = ReadRange(&k, "height", 0.1, 3.0);
    std::string shape = "rectangular";
    k.GetOneOf("shape", &shape, {"rectangular", "round"});
    r.round = shape == "round";
    k.CheckNoUnknownKeys();
    out[name] = r;
  }
  kinds.CheckNoUnknownKeys();
  return out;
}

}  // namespace

const std::string& HomePrior::DefaultPath() {
  static const std::string kPath = std::string(SEEKBENCH_SCENES_DATA_DIR) + "/home_prior.yaml";
  return kPath;
}

const RoomTypePrior& HomePrior::Room(const std::string& type) const {
  const auto it = room_types.find(type);
  if (it == room_types.end()) {
    std::string known;
    for (const auto& [name, _] : room_types) known += (known.empty() ? "" : ", ") + name;
    throw std::invalid_argument("unknown room type '" + type + "' (known: " + known + ")");
  }
  return it->second;
}

HomePrior HomePrior::Load(const std::string& path) {
  YamlMap top(LoadYamlFile(path), path);
  HomePrior prior;
  prior.table_kinds = ReadKinds(&top, "table_kinds");
  prior.furniture_kinds = ReadKinds(&top, "furniture_kinds");
  const YAML::Node rooms = top.raw("room_types");
  YamlMap room_map = top.Child("room_types");
  if (!rooms || !rooms.IsMap() || rooms.size() == 0) top.Fail("room_types", "a map of room types");
  const std::vector<std::string>& groups = CatalogGroups();
  for (const auto& kv : rooms) {
    const std::string type = kv.first.Scalar();
    YamlMap r = room_map.Child(type);
    RoomTypePrior rt;
    YamlMap tables = r.Child("tables");
    std::vector<int> count;
    tables.Get("count", &count);
    if (count.size() != 2 || count[0] < 0 || count[0] > count[1] || count[1] > 6) {
      tables.Fail("count", "[min, max] with 0 <= min <= max <= 6");
    }
    rt.table_count = {count[0], count[1]};
    tables.Get("kinds", &rt.table_kinds);
    if (rt.table_kinds.empty() && count[1] > 0) tables.Fail("kinds", "at least one table kind");
    for (const auto& k : rt.table_kinds) {
      if (!prior.table_kinds.count(k))
        tables.Fail("kinds", "kinds listed under table_kinds, got '" + k + "'");
    }
    tables.CheckNoUnknownKeys();
    r.Get("furniture", &rt.furniture);
    for (const auto& k : rt.furniture) {
      if (!prior.furniture_kinds.count(k))
        r.Fail("furniture", "kinds listed under furniture_kinds, got '" + k + "'");
    }
    const YAML::Node g = r.raw("groups");
    YamlMap gm = r.Child("groups");
    double sum = 0;
    if (g && g.IsMap()) {
      for (const auto& gkv : g) {
        const std::string group = gkv.first.Scalar();
        if (std::find(groups.begin(), groups.end(), group) == groups.end()) {
          gm.Fail(group, "an object group of the catalog");
        }
        double w = 0;
        gm.GetInRange(group, &w, 0.0, 1e6);
        rt.group_weights[group] = w;
        sum += w;
      }
    }
    if (sum <= 0 && count[1] > 0) r.Fail("groups", "object group weights with a positive sum");
    for (auto& [group, w] : rt.group_weights) w /= sum;
    gm.CheckNoUnknownKeys();
    r.CheckNoUnknownKeys();
    prior.room_types[type] = rt;
  }
  room_map.CheckNoUnknownKeys();
  top.CheckNoUnknownKeys();
  return prior;
}

}  // namespace seekbench::scenes
