#pragma once
/// `seekbench train recognizer`: the robot's recognizer, learned offline from rendered views.
/// Each catalog category is instanced (seeded sizes, colours, textures, lighting; every third
/// instance at half resolution), put on a table, and viewed by the robot's head camera from
/// seeded poses 0.6-2.0 m away on any side; each view
/// goes through the agent's own attention and tabletop segmentation, and the cluster of the
/// object gives one database view (VFH, extents, appearance). Everything follows from the
/// seed: the same parameters give the same file.

#include <functional>
#include <string>

#include "perception/inspect.h"
#include "perception/recognizer.h"

namespace seekbench::eval {

struct TrainParams {
  int instances_per_category{10};
  int views_per_instance{5};
  int camera_width{640};
  int camera_height{480};
  std::string render_backend{"osmesa"};
  unsigned long long seed{12345};  // disjoint from episode seeds by construction (own tree)
  double min_distance_m{0.6}, max_distance_m{2.0};  // camera to object, horizontally
  perception::InspectParams inspect;                // as the agent uses them
  perception::FeatureParams features;
  perception::RandomForestParams forest;
  /// Only these categories (empty: the whole catalog), for small test recognizers.
  std::vector<std::string> categories;
};

/// The provenance string a recognizer trained with `params` carries: a cache key.
std::string TrainProvenance(const TrainParams& params);

/// One segmented view of a catalog object, as training and evaluation render it.
struct RenderedView {
  std::string label;
  perception::ObjectFeatures features;
  bool segmented{false};
};

/// A recognizer path as users give it: a folder (existing, or ending in /) means
/// <folder>/recognizer.yml.gz.
std::string RecognizerPath(const std::string& folder_or_file);

/// The word-vector file of a models folder (folder/word_vectors.sbwv), of a recognizer file
/// (its folder's), or the .sbwv file itself.
std::string WordVectorsPath(const std::string& folder_or_file);

/// Loads the recognizer at RecognizerPath(folder_or_file). @throws std::runtime_error.
perception::Recognizer LoadRecognizer(const std::string& folder_or_file);

/// @param progress called after each category with (done, total, label).
perception::Recognizer TrainRecognizer(
    const TrainParams& params,
    const std::function<void(int, int, const std::string&)>& progress = {});

}  // namespace seekbench::eval
