#include "scenes/catalog.h"

#include <algorithm>
#include <stdexcept>

namespace seekbench::scenes {

const std::vector<CategoryModel>& Catalog() {
  using V = Eigen::Vector3d;
  using C = Eigen::Vector3f;
  static const std::vector<CategoryModel> kCatalog = {
      // Table A: hardware tools.
      {"hammer",
       "tools",
       Shape::kBox,
       V(0.30, 0.07, 0.04),
       C(0.55f, 0.12f, 0.10f),
       0.6,
       {"mallet"}},
      {"drill",
       "tools",
       Shape::kBox,
       V(0.20, 0.08, 0.22),
       C(0.90f, 0.75f, 0.10f),
       1.2,
       {"power drill", "drill driver"}},
      {"wrench",
       "tools",
       Shape::kBox,
       V(0.24, 0.06, 0.03),
       C(0.60f, 0.60f, 0.62f),
       0.4,
       {"spanner"}},
      {"tape_measure",
       "tools",
       Shape::kCylinder,
       V(0.08, 0.08, 0.05),
       C(0.95f, 0.45f, 0.05f),
       0.3,
       {"measuring tape", "tape rule"}},
      // Table B: tech gadgets.
      {"laptop",
       "tech",
       Shape::kBox,
       V(0.34, 0.24, 0.03),
       C(0.75f, 0.76f, 0.80f),
       1.5,
       {"notebook computer", "computer"}},
      {"keyboard",
       "tech",
       Shape::kBox,
       V(0.44, 0.14, 0.035),
       C(0.12f, 0.12f, 0.14f),
       0.7,
       {"computer keyboard"}},
      {"mouse",
       "tech",
       Shape::kBox,
       V(0.11, 0.065, 0.04),
       C(0.92f, 0.92f, 0.94f),
       0.1,
       {"computer mouse"}},
      {"speaker",
       "tech",
       Shape::kCylinder,
       V(0.09, 0.09, 0.17),
       C(0.15f, 0.15f, 0.35f),
       0.5,
       {"loudspeaker", "bluetooth speaker"}},
      // Table C: office supplies.
      {"stapler",
       "office",
       Shape::kBox,
       V(0.16, 0.05, 0.065),
       C(0.10f, 0.10f, 0.10f),
       0.3,
       {"staple gun"}},
      {"tape_dispenser",
       "office",
       Shape::kBox,
       V(0.14, 0.06, 0.075),
       C(0.15f, 0.35f, 0.80f),
       0.3,
       {"sellotape dispenser", "tape holder"}},
      {"pen_holder",
       "office",
       Shape::kCylinder,
       V(0.08, 0.08, 0.11),
       C(0.20f, 0.60f, 0.25f),
       0.2,
       {"pencil cup", "pen pot"}},
      {"book",
       "office",
       Shape::kBox,
       V(0.24, 0.17, 0.045),
       C(0.70f, 0.15f, 0.40f),
       0.6,
       {"novel", "notebook"}},
      // Table D: kitchen utensils.
      {"mug",
       "kitchen",
       Shape::kCylinder,
       V(0.085, 0.085, 0.10),
       C(0.95f, 0.95f, 0.92f),
       0.3,
       {"cup", "coffee mug"}},
      {"bowl",
       "kitchen",
       Shape::kCylinder,
       V(0.16, 0.16, 0.07),
       C(0.95f, 0.55f, 0.20f),
       0.3,
       {"dish"}},
      {"bottle",
       "kitchen",
       Shape::kCylinder,
       V(0.07, 0.07, 0.26),
       C(0.15f, 0.55f, 0.30f),
       0.6,
       {"water bottle", "flask"}},
      {"cereal_box",
       "kitchen",
       Shape::kBox,
       V(0.20, 0.07, 0.28),
       C(0.90f, 0.85f, 0.30f),
       0.4,
       {"cereal", "breakfast box"}},
      // Table E: toys.
      {"ball",
       "toys",
       Shape::kSphere,
       V(0.12, 0.12, 0.12),
       C(0.90f, 0.15f, 0.15f),
       0.2,
       {"toy ball"}},
      {"toy_car",
       "toys",
       Shape::kBox,
       V(0.13, 0.06, 0.05),
       C(0.15f, 0.30f, 0.90f),
       0.2,
       {"car", "toy vehicle"}},
      {"teddy_bear",
       "toys",
       Shape::kBox,
       V(0.15, 0.12, 0.21),
       C(0.55f, 0.35f, 0.20f),
       0.3,
       {"plush", "stuffed animal", "teddy"}},
      {"blocks",
       "toys",
       Shape::kBox,
       V(0.07, 0.07, 0.07),
       C(0.30f, 0.80f, 0.30f),
       0.1,
       {"building blocks", "toy bricks"}},
  };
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
  const double s_xy = 1.0 + rng->Uniform(-size_jitter, size_jitter);
  const double s_z = 1.0 + rng->Uniform(-size_jitter, size_jitter);
  o.size_m = Eigen::Vector3d(model.nominal_size_m.x() * s_xy, model.nominal_size_m.y() * s_xy,
                             model.nominal_size_m.z() * s_z);
  if (model.shape == Shape::kSphere) o.size_m = Eigen::Vector3d::Constant(o.size_m.x());
  for (int i = 0; i < 3; ++i) {
    o.rgb[i] = std::clamp(
        model.rgb[i] + static_cast<float>(rng->Uniform(-color_jitter, color_jitter)), 0.0f, 1.0f);
  }
  o.mass_kg = model.mass_kg;
  return o;
}

}  // namespace seekbench::scenes
