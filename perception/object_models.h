#pragma once
/// What the robot knows about kinds of objects: per label, the features its segmentation
/// measured on rendered training views (mean and spread). Produced offline by
/// `seekbench train objects` and loaded here as plain data (DESIGN.md, agent boundary).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace seekbench::perception {

/// Features of one segmented object: footprint major, minor, height (m) and mean colour.
struct ObjectFeatures {
  Eigen::Vector3d extent_m{0, 0, 0};
  Eigen::Vector3f rgb{0, 0, 0};
};

struct ObjectModel {
  std::string label;
  ObjectFeatures mean;
  ObjectFeatures stddev;
  int views{0};
  /// The measured samples themselves: a kind comes in several colours (the catalog's
  /// palettes), which one mean and spread blur together; the recognizer matches colour
  /// against the nearest sample instead.
  std::vector<ObjectFeatures> samples;
};

struct ObjectModelDb {
  std::vector<ObjectModel> models;
  std::string provenance;  // how it was produced (seed, views, code version)

  /// @throws ConfigError naming the file, line and key on a malformed file.
  static ObjectModelDb LoadYaml(const std::string& path);
  /// Writes atomically (temporary file, then rename). @throws std::runtime_error.
  void SaveYaml(const std::string& path) const;
  const ObjectModel* Find(const std::string& label) const;
};

/// Fits a model per label from measured samples (mean and standard deviation).
ObjectModel FitModel(const std::string& label, const std::vector<ObjectFeatures>& samples);

}  // namespace seekbench::perception
