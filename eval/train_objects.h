#pragma once
/// `seekbench train objects`: the robot's object models, learned offline from rendered views.
/// Each catalog category is instanced (seeded sizes and colours), put on a table, viewed by
/// the robot's head camera from seeded approach poses, and measured by the same segmentation
/// the agent runs; the per-label feature statistics are the model.

#include <functional>
#include <string>

#include "perception/object_models.h"

namespace seekbench::eval {

struct TrainParams {
  int instances_per_category{5};
  int views_per_instance{3};
  int camera_width{640};
  int camera_height{480};
  std::string render_backend{"osmesa"};
  unsigned long long seed{12345};  // disjoint from episode seeds by construction (own tree)
};

/// @param progress called after each category with (done, total, label).
perception::ObjectModelDb TrainObjectModels(
    const TrainParams& params,
    const std::function<void(int, int, const std::string&)>& progress = {});

}  // namespace seekbench::eval
