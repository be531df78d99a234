#pragma once
/// The household object catalog: object models in nine categories (kitchen, tableware, food,
/// tools, tech, office, toys, bathroom, bedroom), read from scenes/data/catalog.yaml. A model
/// is data: size, mass and friction ranges, colour palettes, texture patterns, synonyms and
/// a list of shape parts; scenes/object_geometry turns a sampled instance into a mesh, a
/// texture and collision primitives.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/rng.h"
#include "scenes/scene_spec.h"
#include "scenes/texture.h"

namespace seekbench::scenes {

/// One shape part of a model, in the instance's bounding box.
struct PartModel {
  std::string shape;                     // box, cylinder, sphere, capsule, revolve, handle
  char axis{'z'};                        // the axis of round shapes
  Eigen::Vector3d at{0, 0, 0.5};         // centre: x, y in [-0.5, 0.5], z in [0, 1] from the bottom
  Eigen::Vector3d extent{1, 1, 1};       // as fractions of the instance size
  std::vector<Eigen::Vector2f> profile;  // revolve: (radius, z) in [0, 1]
  Paint paint{Paint::kMain};
  bool collide{true};
};

struct CategoryModel {
  std::string name;
  std::string group;  // the category: kitchen, tableware, food, tools, tech, office, ...
  std::vector<std::string> synonyms;       // other words people use for it (the semantic model's)
  Eigen::Vector3d size_min_m, size_max_m;  // bounding box x (long side), y, z
  bool proportional{false};                // x and y scale together
  double mass_min_kg{0.1}, mass_max_kg{0.1};
  double friction{0.8};
  std::vector<Eigen::Vector3f> colors, accents;
  std::vector<std::string> patterns;
  std::string label;  // the word a "label" texture prints
  std::vector<PartModel> parts;
  // Derived: the middle of the ranges, the first colour, the footprint's shape.
  Eigen::Vector3d nominal_size_m;
  Eigen::Vector3f rgb;
  double mass_kg{0.1};
  Shape shape{Shape::kBox};
};

/// The categories of the catalog, in a fixed order.
const std::vector<std::string>& CatalogGroups();
/// All models, in file order. Loaded once from the catalog file.
/// @throws ConfigError (file, line, key) if the file is malformed.
const std::vector<CategoryModel>& Catalog();
/// Loads a catalog file (the built-in one is SEEKBENCH_SCENES_DATA_DIR/catalog.yaml).
std::vector<CategoryModel> LoadCatalog(const std::string& path);
/// The models of one group, in catalog order. @throws std::invalid_argument if unknown.
std::vector<const CategoryModel*> CategoriesInGroup(const std::string& group);
/// @throws std::invalid_argument if `name` is not in the catalog.
const CategoryModel& FindCategory(const std::string& name);

/// An instance of `model` drawn from its ranges and palettes: size (widened by +-size_jitter,
/// relative), colour and accent (jittered by up to +-color_jitter per channel), mass,
/// texture pattern and texture seed.
ObjectInstance SampleInstance(const CategoryModel& model, double size_jitter, double color_jitter,
                              Rng* rng);

}  // namespace seekbench::scenes
