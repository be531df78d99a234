#include "scenes/catalog.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "core/yaml_util.h"

namespace seekbench::scenes {
namespace {

std::string CatalogPath() { return std::string(SEEKBENCH_SCENES_DATA_DIR) + "/catalog.yaml"; }

// Records `key` as read (its node is parsed by the caller).
void MarkRead(YamlMap* m, const std::string& key) {
  YAML::Node unused;
  m->Get(key, &unused);
}
void MarkRead(YamlMap& m, const std::string& key) { MarkRead(&m, key); }

const std::vector<std::string> kShapes = {"box",     "cylinder", "sphere",
                                          "capsule", "revolve",  "handle"};

Eigen::Vector3f ReadColor(YamlMap* m, const std::string& key, const YAML::Node& n) {
  std::vector<float> c;
  try {
    c = n.as<std::vector<float>>();
  } catch (const YAML::Exception&) {
  }
  if (c.size() != 3 || *std::min_element(c.begin(), c.end()) < 0 ||
      *std::max_element(c.begin(), c.end()) > 1) {
    m->Fail(key, "a list of [r, g, b] colours in [0, 1]");
  }
  return Eigen::Vector3f(c[0], c[1], c[2]);
}

std::vector<Eigen::Vector3f> ReadColors(YamlMap* m, const std::string& key) {
  MarkRead(m, key);
  const YAML::Node n = m->raw(key);
  if (!n || !n.IsSequence() || n.size() == 0) m->Fail(key, "a non-empty list of [r, g, b] colours");
  std::vector<Eigen::Vector3f> out;
  for (const auto& c : n) out.push_back(ReadColor(m, key, c));
  return out;
}

std::vector<Eigen::Vector2f> ReadProfile(YamlMap* m, const std::string& key, const YAML::Node& n) {
  std::vector<std::vector<float>> pts;
  try {
    pts = n.as<std::vector<std::vector<float>>>();
  } catch (const YAML::Exception&) {
  }
  bool ok = pts.size() >= 3;
  std::vector<Eigen::Vector2f> out;
  for (const auto& p : pts) {
    ok = ok && p.size() == 2 && p[0] >= 0 && p[0] <= 1 && p[1] >= 0 && p[1] <= 1;
    if (ok) out.emplace_back(p[0], p[1]);
  }
  ok = ok && out.front().x() == 0 && out.back().x() == 0;
  if (!ok)
    m->Fail(key, "a profile: at least 3 [radius, z] points in [0, 1], first and last radius 0");
  return out;
}

Eigen::Vector3d ReadVec3(YamlMap* m, const std::string& key, Eigen::Vector3d def, double lo,
                         double hi) {
  std::vector<double> v = {def.x(), def.y(), def.z()};
  m->Get(key, &v);
  if (v.size() != 3 || *std::min_element(v.begin(), v.end()) < lo ||
      *std::max_element(v.begin(), v.end()) > hi) {
    m->Fail(key, "three numbers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

void ReadRange(YamlMap* m, const std::string& key, double lo, double hi, double* a, double* b) {
  std::vector<double> v;
  m->Get(key, &v);
  if (v.size() != 2 || v[0] < lo || v[1] > hi || v[0] > v[1]) {
    m->Fail(key,
            "[min, max] with " + std::to_string(lo) + " <= min <= max <= " + std::to_string(hi));
  }
  *a = v[0];
  *b = v[1];
}

PartModel ReadPart(const YAML::Node& node, const std::string& file, const std::string& prefix,
                   const std::map<std::string, std::vector<Eigen::Vector2f>>& profiles) {
  YamlMap m(node, file, prefix);
  PartModel p;
  m.GetOneOf("shape", &p.shape, kShapes);
  if (!m.Has("shape")) m.Fail("shape", "one of box, cylinder, sphere, capsule, revolve, handle");
  std::string axis = "z";
  m.GetOneOf("axis", &axis, {"x", "y", "z"});
  p.axis = axis[0];
  p.at = ReadVec3(&m, "at", p.at, -0.5, 1.0);
  p.extent = ReadVec3(&m, "extent", p.extent, 0.01, 1.0);
  std::string paint = "main";
  m.GetOneOf("paint", &paint, {"main", "accent", "dark", "light", "metal"});
  p.paint = PaintFromName(paint);
  m.Get("collide", &p.collide);
  const YAML::Node prof = m.raw("profile");
  MarkRead(m, "profile");
  if (p.shape == "revolve") {
    if (!prof) m.Fail("profile", "a profile name or a list of [radius, z] points");
    if (prof.IsScalar()) {
      const auto it = profiles.find(prof.Scalar());
      if (it == profiles.end()) m.Fail("profile", "a profile listed under 'profiles'");
      p.profile = it->second;
    } else {
      p.profile = ReadProfile(&m, "profile", prof);
    }
  } else if (prof) {
    m.Fail("profile", "no profile (only revolve parts have one)");
  }
  m.CheckNoUnknownKeys();
  return p;
}

}  // namespace

const std::vector<std::string>& CatalogGroups() {
  static const std::vector<std::string> kGroups = {
      "kitchen", "tableware", "food", "tools", "tech", "office", "toys", "bathroom", "bedroom"};
  return kGroups;
}

std::vector<CategoryModel> LoadCatalog(const std::string& path) {
  YamlMap top(LoadYamlFile(path), path);
  std::map<std::string, std::vector<Eigen::Vector2f>> profiles;
  {
    YamlMap pm = top.Child("profiles");
    const YAML::Node pn = top.raw("profiles");
    if (pn && pn.IsMap()) {
      for (const auto& kv : pn) {
        const std::string name = kv.first.Scalar();
        MarkRead(pm, name);
        profiles[name] = ReadProfile(&pm, name, kv.second);
      }
    }
    pm.CheckNoUnknownKeys();
  }
  const YAML::Node models = top.raw("models");
  YamlMap mm = top.Child("models");
  if (!models || !models.IsMap() || models.size() == 0)
    top.Fail("models", "a map of object models");
  std::vector<CategoryModel> out;
  for (const auto& kv : models) {
    CategoryModel c;
    c.name = kv.first.Scalar();
    YamlMap m = mm.Child(c.name);
    m.GetOneOf("category", &c.group, CatalogGroups());
    if (!m.Has("category")) m.Fail("category", "one of the nine categories");
    m.Get("synonyms", &c.synonyms);
    {
      std::vector<std::vector<double>> size;
      m.Get("size", &size);
      bool ok = size.size() == 3;
      for (int i = 0; ok && i < 3; ++i) {
        ok = size[i].size() == 2 && size[i][0] >= 0.005 && size[i][0] <= size[i][1] &&
             size[i][1] <= 1.0;
        if (ok) {
          c.size_min_m[i] = size[i][0];
          c.size_max_m[i] = size[i][1];
        }
      }
      if (!ok) m.Fail("size", "[[x_min, x_max], [y_min, y_max], [z_min, z_max]] in metres");
    }
    m.Get("proportional", &c.proportional);
    ReadRange(&m, "mass", 0.005, 20.0, &c.mass_min_kg, &c.mass_max_kg);
    m.GetInRange("friction", &c.friction, 0.05, 2.0);
    c.colors = ReadColors(&m, "colors");
    c.accents = ReadColors(&m, "accents");
    m.Get("patterns", &c.patterns);
    if (c.patterns.empty()) m.Fail("patterns", "a non-empty list of texture patterns");
    for (const auto& p : c.patterns) {
      if (std::find(PatternNames().begin(), PatternNames().end(), p) == PatternNames().end()) {
        m.Fail("patterns", "patterns among plain, stripes, label, logo, dots, checker, grain");
      }
    }
    c.label = c.name.substr(0, c.name.find('_'));
    m.Get("label", &c.label);
    const YAML::Node parts = m.raw("parts");
    MarkRead(m, "parts");
    if (!parts || !parts.IsSequence() || parts.size() == 0) m.Fail("parts", "a list of parts");
    for (std::size_t i = 0; i < parts.size(); ++i) {
      c.parts.push_back(ReadPart(
          parts[i], path, "models." + c.name + ".parts[" + std::to_string(i) + "]", profiles));
    }
    if (std::none_of(c.parts.begin(), c.parts.end(), [](const auto& p) { return p.collide; })) {
      m.Fail("parts", "at least one part that collides");
    }
    m.CheckNoUnknownKeys();
    c.nominal_size_m = 0.5 * (c.size_min_m + c.size_max_m);
    c.rgb = c.colors.front();
    c.mass_kg = 0.5 * (c.mass_min_kg + c.mass_max_kg);
    const PartModel& p0 = c.parts.front();
    if (c.parts.size() == 1 && p0.shape == "sphere") {
      c.shape = Shape::kSphere;
    } else if (c.parts.size() == 1 && p0.axis == 'z' &&
               (p0.shape == "cylinder" || p0.shape == "revolve")) {
      c.shape = Shape::kCylinder;
    }
    out.push_back(std::move(c));
  }
  mm.CheckNoUnknownKeys();
  top.CheckNoUnknownKeys();
  return out;
}

const std::vector<CategoryModel>& Catalog() {
  static const std::vector<CategoryModel> kCatalog = LoadCatalog(CatalogPath());
  return kCatalog;
}

std::vector<const CategoryModel*> CategoriesInGroup(const std::string& group) {
  std::vector<const CategoryModel*> out;
  for (const auto& c : Catalog()) {
    if (c.group == group) out.push_back(&c);
  }
  if (out.empty()) throw std::invalid_argument("unknown object group '" + group + "'");
  return out;
}

const CategoryModel& FindCategory(const std::string& name) {
  for (const auto& c : Catalog()) {
    if (c.name == name) return c;
  }
  throw std::invalid_argument("unknown object category '" + name + "'");
}

ObjectInstance SampleInstance(const CategoryModel& model, double size_jitter, double color_jitter,
                              Rng* rng) {
  ObjectInstance o;
  o.category = model.name;
  o.shape = model.shape;
  const auto in = [&](int i, double t, double scale) {
    return (model.size_min_m[i] + t * (model.size_max_m[i] - model.size_min_m[i])) * scale;
  };
  // Proportional models draw one fraction and one jitter for x and y, so round stays round.
  const double tx = rng->Uniform(0, 1), sx = 1.0 + rng->Uniform(-size_jitter, size_jitter);
  o.size_m.x() = in(0, tx, sx);
  if (model.proportional) {
    o.size_m.y() = in(1, tx, sx);
  } else {
    const double ty = rng->Uniform(0, 1);
    o.size_m.y() = in(1, ty, 1.0 + rng->Uniform(-size_jitter, size_jitter));
  }
  const double tz = rng->Uniform(0, 1);
  o.size_m.z() = in(2, tz, 1.0 + rng->Uniform(-size_jitter, size_jitter));
  const auto jitter = [&](const Eigen::Vector3f& c) {
    Eigen::Vector3f out;
    for (int i = 0; i < 3; ++i) {
      out[i] = std::clamp(c[i] + static_cast<float>(rng->Uniform(-color_jitter, color_jitter)),
                          0.0f, 1.0f);
    }
    return out;
  };
  const int n_colors = static_cast<int>(model.colors.size());
  const int n_accents = static_cast<int>(model.accents.size());
  o.rgb = jitter(model.colors[rng->UniformInt(0, n_colors - 1)]);
  o.accent_rgb = jitter(model.accents[rng->UniformInt(0, n_accents - 1)]);
  o.pattern = model.patterns[rng->UniformInt(0, static_cast<int>(model.patterns.size()) - 1)];
  o.texture_seed = rng->engine()();
  o.mass_kg = rng->Uniform(model.mass_min_kg, model.mass_max_kg);
  o.friction = model.friction;
  return o;
}

}  // namespace seekbench::scenes
