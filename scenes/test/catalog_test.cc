// The object catalog: its size and spread, every model's geometry, and strict loading.

#include "scenes/catalog.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <set>

#include "core/error.h"
#include "robots/shelly.h"
#include "scenes/object_geometry.h"

namespace seekbench::scenes {
namespace {

TEST(CatalogTest, SixtyModelsInNineCategoriesWithTheThesisObjects) {
  const auto& catalog = Catalog();
  EXPECT_GE(catalog.size(), 60u);
  std::set<std::string> groups, names;
  for (const auto& c : catalog) {
    groups.insert(c.group);
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate " << c.name;
    EXPECT_FALSE(c.synonyms.empty()) << c.name;
  }
  EXPECT_EQ(groups.size(), CatalogGroups().size());
  for (const auto& g : CatalogGroups()) EXPECT_GE(CategoriesInGroup(g).size(), 6u) << g;
  // Named in the thesis (ch. 8 and the themes of ch. 4).
  for (const char* n : {"cereal_box", "cup", "mug", "laptop", "monitor", "water_bottle", "hammer",
                        "stapler", "toy_car", "keyboard"}) {
    EXPECT_TRUE(names.count(n)) << n;
  }
  EXPECT_THROW(FindCategory("unicorn"), std::invalid_argument);
}

// Graspable: some collision primitive fits between the open fingers across its narrowest
// side and is at least 8 mm there (a gripper that can turn its hand to that side; Shelly's arm
// has no wrist roll, so flat objects need one). The narrowest such width, or infinity.
double NarrowestGraspable(const ObjectGeometry& g, double opening) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& c : g.collision) {
    const double across = c.type == "box" ? 2 * c.size.minCoeff() : 2 * c.size.x();
    if (across >= 0.008 && across <= opening) best = std::min(best, across);
  }
  return best;
}

TEST(CatalogTest, EveryModelIsAClosedTexturedGraspableShape) {
  const robots::ShellyParams robot;
  const double opening = 2 * robot.gripper_max_m - 0.01;  // finger faces apart, fully open
  for (const auto& model : Catalog()) {
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      Rng rng = Rng(seed).Child(model.name);
      ObjectInstance o = SampleInstance(model, 0.0, 0.05, &rng);
      o.name = model.name + "_0";
      for (int i = 0; i < 3; ++i) {
        EXPECT_GE(o.size_m[i], model.size_min_m[i] - 1e-12) << model.name;
        EXPECT_LE(o.size_m[i], model.size_max_m[i] + 1e-12) << model.name;
      }
      const ObjectGeometry g = BuildObjectGeometry(model, o);
      EXPECT_GT(g.visual.Volume(), 0.0) << model.name;
      const Eigen::AlignedBox3f b = g.visual.Bounds();
      const Eigen::Vector3f half =
          (0.5 * o.size_m).cast<float>() + Eigen::Vector3f::Constant(2e-3f);
      EXPECT_TRUE((b.max().array() <= half.array()).all() &&
                  (b.min().array() >= -half.array()).all())
          << model.name << ": mesh leaves its bounding box " << b.min().transpose() << " / "
          << b.max().transpose();
      for (const auto& t : g.visual.uv) {
        EXPECT_TRUE(t.x() >= 0 && t.x() <= 1 && t.y() >= 0 && t.y() <= 1) << model.name;
      }
      EXPECT_EQ(g.texture_rgb.size(), 3u * kTextureWidth * kTextureHeight);
      ASSERT_FALSE(g.collision.empty()) << model.name;
      EXPECT_LE(NarrowestGraspable(g, opening), opening) << model.name << " cannot be grasped";
      EXPECT_LE(o.mass_kg, 4.0) << model.name;
      EXPECT_LE(o.size_m.maxCoeff(), 0.6) << model.name;
    }
  }
}

TEST(CatalogTest, InstancesVaryAndAreDeterministic) {
  const CategoryModel& mug = FindCategory("mug");
  Rng a(1), b(1), c(2);
  const ObjectInstance x = SampleInstance(mug, 0.0, 0.05, &a),
                       y = SampleInstance(mug, 0.0, 0.05, &b),
                       z = SampleInstance(mug, 0.0, 0.05, &c);
  EXPECT_EQ(x.size_m, y.size_m);
  EXPECT_EQ(x.texture_seed, y.texture_seed);
  EXPECT_NE(x.size_m, z.size_m);
  EXPECT_EQ(DrawTexture({x.pattern, x.rgb, x.accent_rgb, "coffee", x.texture_seed}),
            DrawTexture({y.pattern, y.rgb, y.accent_rgb, "coffee", y.texture_seed}));
  // A mug's handle is in its collision shape: capsules beside the body.
  const ObjectGeometry g = BuildObjectGeometry(mug, x);
  EXPECT_GE(std::count_if(g.collision.begin(), g.collision.end(),
                          [](const auto& p) { return p.type == "capsule"; }),
            3);
}

void ExpectLoadError(const std::string& yaml, const std::string& where) {
  const std::string path = ::testing::TempDir() + "/bad_catalog.yaml";
  std::ofstream(path) << yaml;
  try {
    LoadCatalog(path);
    FAIL() << "no error for " << yaml;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
  }
}

TEST(CatalogTest, BadEntriesNameFileLineAndKey) {
  const std::string ok =
      "models:\n  thing:\n    category: toys\n    synonyms: [item]\n"
      "    size: [[0.05, 0.06], [0.05, 0.06], [0.05, 0.06]]\n    mass: [0.1, 0.2]\n"
      "    friction: 0.8\n    colors: [[1, 0, 0]]\n    accents: [[0, 0, 1]]\n"
      "    patterns: [plain]\n    parts:\n      - {shape: box}\n";
  const std::string ok_path = ::testing::TempDir() + "/ok_catalog.yaml";
  { std::ofstream(ok_path) << ok; }
  EXPECT_EQ(LoadCatalog(ok_path).size(), 1u);
  std::string bad = ok;
  bad.replace(bad.find("toys"), 4, "garage");
  ExpectLoadError(bad, "bad_catalog.yaml:3: key 'models.thing.category'");
  bad = ok;
  bad.replace(bad.find("{shape: box}"), 12, "{shape: box, colour: red}");
  ExpectLoadError(bad, "key 'models.thing.parts[0].colour'");
  bad = ok;
  bad.replace(bad.find("{shape: box}"), 12, "{shape: revolve, profile: teapot}");
  ExpectLoadError(bad, "key 'models.thing.parts[0].profile'");
  bad = ok;
  bad.replace(bad.find("[0.05, 0.06], [0.05, 0.06], [0.05, 0.06]"), 40, "[0.05, 0.06]");
  ExpectLoadError(bad, "key 'models.thing.size'");
}

}  // namespace
}  // namespace seekbench::scenes
