#include "scenes/generate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenes/mjcf_writer.h"
#include "scenes/scene_json.h"

namespace seekbench::scenes {
namespace {

TEST(ThesisTwoRoomsTest, HasTablesAToEWithTheirGroups) {
  Rng rng(0);
  const SceneSpec s = Generate(SceneParams{}, &rng);
  ASSERT_EQ(s.tables.size(), 5u);
  ASSERT_EQ(s.rooms.size(), 2u);
  EXPECT_EQ(s.tables[0].name, "A");
  EXPECT_EQ(s.objects.size(), 15u);
  for (const auto& o : s.objects) {
    EXPECT_GE(o.table, 0);
    EXPECT_NEAR(o.position_W.z(), s.tables[o.table].height_m, 1e-12);
  }
}

TEST(ThesisTwoRoomsTest, DeterministicInSeedAndVariesAcrossSeeds) {
  Rng a(5), b(5), c(6);
  const SceneSpec sa = Generate(SceneParams{}, &a), sb = Generate(SceneParams{}, &b),
                  sc = Generate(SceneParams{}, &c);
  robots::ShellyParams robot;
  EXPECT_EQ(ToMjcf(sa, robot, {}), ToMjcf(sb, robot, {}));
  EXPECT_NE(ToMjcf(sa, robot, {}), ToMjcf(sc, robot, {}));
  EXPECT_EQ(sa.robot_start.x_m, sb.robot_start.x_m);
}

TEST(ThesisTwoRoomsTest, ObjectsDoNotTouchAndStayOnTheTop) {
  // Sample points on each object's footprint and check none lies inside another's footprint
  // grown by 4 cm, and all lie on the table top.
  auto inside = [](const ObjectInstance& o, const Eigen::Vector2d& p, double grow) {
    const Eigen::Vector2d d = p - o.position_W.head<2>();
    const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
    return std::abs(c * d.x() + s * d.y()) < 0.5 * o.size_m.x() + grow &&
           std::abs(-s * d.x() + c * d.y()) < 0.5 * o.size_m.y() + grow;
  };
  for (int seed = 0; seed < 20; ++seed) {
    Rng rng(seed);
    SceneParams p;
    p.objects_per_table = 4;
    const SceneSpec s = Generate(p, &rng);
    for (const auto& a : s.objects) {
      const Table& t = s.tables[a.table];
      for (double fu : {-0.5, 0.5}) {
        for (double fv : {-0.5, 0.5}) {
          const double c = std::cos(a.yaw_rad), sn = std::sin(a.yaw_rad);
          const Eigen::Vector2d corner =
              a.position_W.head<2>() +
              Eigen::Vector2d(c * fu * a.size_m.x() - sn * fv * a.size_m.y(),
                              sn * fu * a.size_m.x() + c * fv * a.size_m.y());
          const Eigen::Vector2d d = corner - t.pose.position();
          const double tc = std::cos(t.pose.yaw_rad), ts = std::sin(t.pose.yaw_rad);
          EXPECT_LT(std::abs(tc * d.x() + ts * d.y()), 0.5 * t.length_m) << "seed " << seed;
          EXPECT_LT(std::abs(-ts * d.x() + tc * d.y()), 0.5 * t.width_m) << "seed " << seed;
          for (const auto& b : s.objects) {
            if (&a != &b) {
              EXPECT_FALSE(inside(b, corner, 0.04)) << a.name << " " << b.name;
            }
          }
        }
      }
    }
  }
}

TEST(GenerateTest, UnknownGeneratorThrows) {
  Rng rng(0);
  SceneParams p;
  p.generator = "castle";
  EXPECT_THROW(Generate(p, &rng), std::invalid_argument);
}

}  // namespace
}  // namespace seekbench::scenes

namespace seekbench::scenes {
namespace {

TEST(HazardsTest, AreAddedAsAskedAndKeepTheirDistances) {
  SceneParams p;
  p.generator = "procedural";
  p.rooms = 6;
  p.hazards.closed_doors = 1;
  p.hazards.people_in_doorways = 1;
  p.hazards.floor_boxes = 3;
  Rng a(5), b(5);
  const SceneSpec s = Generate(p, &a);
  ASSERT_EQ(s.hazards.size(), 5u);
  EXPECT_EQ(SceneToJson(s), SceneToJson(Generate(p, &b)));  // deterministic in the seed
  int doors = 0, people = 0, boxes = 0;
  for (const auto& h : s.hazards) {
    if (h.kind == Hazard::Kind::kFloorBox) {
      ++boxes;
      for (const auto& t : s.tables) {
        EXPECT_GT(DistanceToRect(t.pose, t.length_m, t.width_m, h.pose.position()), 1.0) << h.name;
      }
      EXPECT_GE(h.height_m, 0.45);  // above the base laser's 0.36 m
    } else {
      ASSERT_GE(h.door, 0);
      EXPECT_LT((h.pose.position() - s.doors[h.door].center).norm(),
                0.21 * s.doors[h.door].width_m);
      (h.kind == Hazard::Kind::kClosedDoor ? doors : people)++;
    }
  }
  EXPECT_EQ(doors, 1);
  EXPECT_EQ(people, 1);
  EXPECT_EQ(boxes, 3);
  // Without hazards the home is the same as before: they draw from their own stream.
  SceneParams plain = p;
  plain.hazards = HazardParams{};
  Rng c(5);
  SceneSpec without = Generate(plain, &c);
  EXPECT_TRUE(without.hazards.empty());
  without.hazards = s.hazards;
  EXPECT_EQ(SceneToJson(without), SceneToJson(s));
}

TEST(HazardsTest, NamedDoorsCloseAndUnknownNamesAreErrors) {
  SceneParams p;
  p.hazards.closed_door_names = {"door_1_2"};
  Rng rng(0);
  const SceneSpec s = Generate(p, &rng);
  ASSERT_EQ(s.hazards.size(), 1u);
  EXPECT_EQ(s.hazards[0].kind, Hazard::Kind::kClosedDoor);
  EXPECT_NEAR(s.hazards[0].pose.x_m, 5.5, 1e-9);  // across the opening in the wall x = 5.5
  EXPECT_NEAR(std::abs(s.hazards[0].pose.yaw_rad), M_PI / 2, 1e-9);
  p.hazards.closed_door_names = {"front_door"};
  Rng again(0);
  try {
    Generate(p, &again);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no door 'front_door'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("door_1_2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seekbench::scenes
