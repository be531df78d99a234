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

/// @param progress called after each category with (done, total, label).
perception::Recognizer TrainRecognizer(
    const TrainParams& params,
    const std::function<void(int, int, const std::string&)>& progress = {});

}  // namespace seekbench::eval
