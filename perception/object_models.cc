#include "perception/object_models.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/yaml_util.h"

namespace seekbench::perception {

ObjectModel FitModel(const std::string& label, const std::vector<ObjectFeatures>& samples) {
  if (samples.empty()) throw std::invalid_argument("FitModel: no samples for '" + label + "'");
  ObjectModel m;
  m.label = label;
  m.views = static_cast<int>(samples.size());
  for (const auto& s : samples) {
    m.mean.extent_m += s.extent_m / samples.size();
    m.mean.rgb += s.rgb / static_cast<float>(samples.size());
  }
  for (const auto& s : samples) {
    m.stddev.extent_m += (s.extent_m - m.mean.extent_m).cwiseAbs2() / samples.size();
    m.stddev.rgb += (s.rgb - m.mean.rgb).cwiseAbs2() / static_cast<float>(samples.size());
  }
  m.stddev.extent_m = m.stddev.extent_m.cwiseSqrt();
  m.stddev.rgb = m.stddev.rgb.cwiseSqrt();
  m.samples = samples;
  return m;
}

const ObjectModel* ObjectModelDb::Find(const std::string& label) const {
  for (const auto& m : models) {
    if (m.label == label) return &m;
  }
  return nullptr;
}

namespace {
template <class V>
void ReadVec3(YamlMap* map, const std::string& key, V* v) {
  const YAML::Node n = map->raw(key);
  std::vector<double> xs;
  map->Get(key, &xs);
  if (!n || xs.size() != 3) map->Fail(key, "a list of 3 numbers");
  for (int i = 0; i < 3; ++i) (*v)[i] = static_cast<typename V::Scalar>(xs[i]);
}
template <class V>
std::string Vec3(const V& v) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "[%.6g, %.6g, %.6g]", double(v[0]), double(v[1]), double(v[2]));
  return buf;
}
}  // namespace

ObjectModelDb ObjectModelDb::LoadYaml(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  YamlMap top(root, path);
  ObjectModelDb db;
  top.Get("provenance", &db.provenance);
  YAML::Node list;
  top.Get("models", &list);
  if (!list || !list.IsSequence() || list.size() == 0)
    top.Fail("models", "a non-empty list of models");
  for (std::size_t i = 0; i < list.size(); ++i) {
    YamlMap m(list[i], path, "models[" + std::to_string(i) + "]");
    ObjectModel om;
    m.Get("label", &om.label);
    if (om.label.empty()) m.Fail("label", "a non-empty label");
    m.Get("views", &om.views);
    ReadVec3(&m, "extent_m", &om.mean.extent_m);
    ReadVec3(&m, "extent_stddev_m", &om.stddev.extent_m);
    ReadVec3(&m, "rgb", &om.mean.rgb);
    ReadVec3(&m, "rgb_stddev", &om.stddev.rgb);
    std::vector<std::vector<double>> samples;
    m.Get("samples", &samples);
    for (const auto& x : samples) {
      if (x.size() != 6) m.Fail("samples", "a list of [major, minor, height, r, g, b] samples");
      om.samples.push_back({Eigen::Vector3d(x[0], x[1], x[2]),
                            Eigen::Vector3f(static_cast<float>(x[3]), static_cast<float>(x[4]),
                                            static_cast<float>(x[5]))});
    }
    m.CheckNoUnknownKeys();
    db.models.push_back(om);
  }
  top.CheckNoUnknownKeys();
  return db;
}

void ObjectModelDb::SaveYaml(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream os(tmp);
    if (!os) throw std::runtime_error("cannot write " + tmp);
    os << "# Object models measured by seekbench's own segmentation on rendered views.\n";
    os << "provenance: \"" << provenance << "\"\n";
    os << "models:\n";
    for (const auto& m : models) {
      os << "  - label: " << m.label << "\n"
         << "    views: " << m.views << "\n"
         << "    extent_m: " << Vec3(m.mean.extent_m) << "\n"
         << "    extent_stddev_m: " << Vec3(m.stddev.extent_m) << "\n"
         << "    rgb: " << Vec3(m.mean.rgb) << "\n"
         << "    rgb_stddev: " << Vec3(m.stddev.rgb) << "\n";
      if (!m.samples.empty()) {
        os << "    samples:\n";
        for (const auto& x : m.samples) {
          char buf[192];
          std::snprintf(buf, sizeof(buf), "      - [%.5g, %.5g, %.5g, %.4g, %.4g, %.4g]\n",
                        x.extent_m[0], x.extent_m[1], x.extent_m[2], double(x.rgb[0]),
                        double(x.rgb[1]), double(x.rgb[2]));
          os << buf;
        }
      }
    }
    if (!os) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace seekbench::perception
