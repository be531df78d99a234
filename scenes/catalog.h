#pragma once
/// The household object catalog: categories grouped as in the thesis' two-room experiment
/// (ch. 4 Fig. 8: tools, tech gadgets, office supplies, kitchen utensils, toys), each with a
/// primitive shape, nominal size and colour. Instances vary size and colour from a seed.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/rng.h"
#include "scenes/scene_spec.h"

namespace seekbench::scenes {

struct CategoryModel {
  std::string name;
  std::string group;  // tools, tech, office, kitchen, toys
  Shape shape;
  Eigen::Vector3d nominal_size_m;  // as ObjectInstance::size_m
  Eigen::Vector3f rgb;
  double mass_kg;
  std::vector<std::string> synonyms;  // other words people use for it (the semantic model's)
};

/// All categories, in a fixed order.
const std::vector<CategoryModel>& Catalog();
/// The categories of one group, in catalog order. @throws std::invalid_argument if unknown.
std::vector<const CategoryModel*> CategoriesInGroup(const std::string& group);
/// @throws std::invalid_argument if `name` is not in the catalog.
const CategoryModel& FindCategory(const std::string& name);

/// An instance of `model`: size scaled by up to +-size_jitter, colour jittered by up to
/// +-color_jitter per channel.
ObjectInstance SampleInstance(const CategoryModel& model, double size_jitter, double color_jitter,
                              Rng* rng);

}  // namespace seekbench::scenes
