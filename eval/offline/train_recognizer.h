#pragma once
/// `seekbench train recognizer`: the robot's recognizer, learned offline from rendered views.
/// - The catalog: each category is instanced (seeded sizes, colours, textures, lighting; every
///   third instance at half resolution), put alone on a table, and viewed by the robot's head
///   camera from seeded poses 0.6-2.0 m away on any side.
/// - Homes of training seeds (100 and up): the views `eval perception` renders around every
///   table, where objects stand among neighbours that occlude them and merge with them, under
///   the home's lights. Each object's best cluster (IoU >= 0.5) is a view of its category.
/// Each view goes through the agent's own attention and tabletop segmentation, and the
/// object's cluster gives one database view (VFH, extents, appearance). Everything follows
/// from the seeds: the same parameters give the same file.

#include <functional>
#include <string>

#include "perception/inspect.h"
#include "perception/recognizer.h"
#include "scenarios/scenario.h"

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
  /// Homes whose views join the catalog's: each scenario (its camera as above) on its seeds.
  struct Homes {
    scenarios::Scenario scenario;
    std::vector<long long> seeds;  // 100 and up
  };
  std::vector<Homes> homes;
  int home_views_per_table{4};
};

/// The homes of `params` as the recognizer records them (TrainingHomeName).
std::vector<std::string> TrainingHomeNames(const TrainParams& params);

/// The provenance string a recognizer trained with `params` carries: a cache key.
std::string TrainProvenance(const TrainParams& params);

/// @param progress called after each category and each home with (done, total, what).
/// @throws std::invalid_argument on a home seed below 100.
perception::Recognizer TrainRecognizer(
    const TrainParams& params,
    const std::function<void(int, int, const std::string&)>& progress = {});

}  // namespace seekbench::eval
