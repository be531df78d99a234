#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <tuple>

#include "core/error.h"
#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/home_prior.h"
#include "scenes/mjcf_writer.h"
#include "scenes/validate.h"

namespace seekbench::scenes {
namespace {

SceneParams Procedural(int rooms) {
  SceneParams p;
  p.generator = "procedural";
  p.rooms = rooms;
  return p;
}

// Rooms are connected through doors (the topological room graph of thesis ch. 3).
bool Connected(const SceneSpec& s) {
  std::vector<int> seen(s.rooms.size(), 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  while (!stack.empty()) {
    const int r = stack.back();
    stack.pop_back();
    for (const auto& d : s.doors) {
      for (const auto& [a, b] : {std::pair{d.room_a, d.room_b}, {d.room_b, d.room_a}}) {
        if (a == r && !seen[b]) seen[b] = 1, stack.push_back(b);
      }
    }
  }
  return std::all_of(seen.begin(), seen.end(), [](int v) { return v; });
}

TEST(ProceduralTest, LayoutInvariantsOver200Seeds) {
  std::set<std::string> categories_seen, table_kinds;
  int round_tables = 0;
  for (int seed = 0; seed < 200; ++seed) {
    Rng rng(seed);
    const int rooms = 1 + seed % 12;
    const SceneSpec s = Generate(Procedural(rooms), &rng);
    ASSERT_EQ(static_cast<int>(s.rooms.size()), rooms) << "seed " << seed;
    EXPECT_TRUE(Connected(s)) << "seed " << seed;
    EXPECT_TRUE(Validate(s).empty()) << "seed " << seed << ": " << Validate(s).front();
    EXPECT_FALSE(s.tables.empty()) << "seed " << seed;
    // Rooms tile the footprint without overlap.
    double area = 0;
    for (const auto& r : s.rooms) {
      area += r.rect.width() * r.rect.depth();
      EXPECT_GE(std::min(r.rect.width(), r.rect.depth()), 2.6 - 1e-9);
    }
    EXPECT_NEAR(area, s.footprint.width() * s.footprint.depth(), 1e-6) << "seed " << seed;
    for (const auto& t : s.tables) {
      EXPECT_GE(t.height_m, 0.4);
      EXPECT_LE(t.height_m, 1.1);
      EXPECT_TRUE(s.rooms[t.room].rect.Contains(t.pose.position())) << "seed " << seed;
      table_kinds.insert(t.kind);
      round_tables += t.round;
      if (t.round) {
        EXPECT_EQ(t.length_m, t.width_m);
      }
    }
    // Objects on a round table stand on its inscribed square (what it collides with).
    for (const auto& o : s.objects) {
      const Table& t = s.tables[o.table];
      if (!t.round) continue;
      const Eigen::Vector2d d = o.position_W.head<2>() - t.pose.position();
      const double c = std::cos(t.pose.yaw_rad), sn = std::sin(t.pose.yaw_rad);
      const double u = c * d.x() + sn * d.y(), v = -sn * d.x() + c * d.y();
      const double a = o.yaw_rad - t.pose.yaw_rad;
      const double eu =
          0.5 * (std::abs(std::cos(a)) * o.size_m.x() + std::abs(std::sin(a)) * o.size_m.y());
      const double ev =
          0.5 * (std::abs(std::sin(a)) * o.size_m.x() + std::abs(std::cos(a)) * o.size_m.y());
      const double half = 0.5 * t.length_m / std::sqrt(2.0) + 1e-9;
      EXPECT_LE(std::abs(u) + eu, half) << o.name << ", seed " << seed;
      EXPECT_LE(std::abs(v) + ev, half) << o.name << ", seed " << seed;
    }
    std::set<std::string> cats;
    for (const auto& o : s.objects) {
      EXPECT_TRUE(cats.insert(o.category).second) << "one instance per category, seed " << seed;
      categories_seen.insert(o.category);
    }
  }
  EXPECT_GE(categories_seen.size(), 60u);
  EXPECT_GE(table_kinds.size(), 10u);  // several sizes and shapes
  EXPECT_GT(round_tables, 20);
}

TEST(ProceduralTest, SameSeedSameHomeAndMjcf) {
  Rng a(42), b(42), c(43);
  const robots::ShellyParams robot;
  const MjcfModel x = ToMjcf(Generate(Procedural(7), &a), robot, {});
  EXPECT_EQ(x, ToMjcf(Generate(Procedural(7), &b), robot, {}));
  EXPECT_NE(x, ToMjcf(Generate(Procedural(7), &c), robot, {}));
}

TEST(ProceduralTest, ObjectsFollowThePriorAndMisplacedRate) {
  const HomePrior prior = HomePrior::Load(HomePrior::DefaultPath());
  auto count = [&](double rate) {
    int misplaced = 0, total = 0, unlikely = 0;
    for (int seed = 0; seed < 60; ++seed) {
      Rng rng(seed);
      SceneParams p = Procedural(7);
      p.misplaced_rate = rate;
      const SceneSpec s = Generate(p, &rng);
      for (const auto& o : s.objects) {
        ++total;
        misplaced += o.misplaced;
        const auto& w = prior.Room(s.rooms[s.tables[o.table].room].type).group_weights;
        std::string group;
        for (const auto& c : Catalog()) {
          if (c.name == o.category) group = c.group;
        }
        const auto it = w.find(group);
        unlikely += it == w.end() || it->second < 0.1;
      }
    }
    return std::tuple{misplaced, total, unlikely};
  };
  const auto [m0, t0, u0] = count(0.0);
  EXPECT_EQ(m0, 0);
  EXPECT_LT(u0, 0.15 * t0);  // without misplacing, unlikely groups are rare
  const auto [m3, t3, u3] = count(0.3);
  EXPECT_NEAR(static_cast<double>(m3) / t3, 0.3, 0.08);
  EXPECT_GT(u3, u0);
}

TEST(ProceduralTest, ImpossibleParametersFailClearly) {
  Rng rng(0);
  SceneParams p = Procedural(3);
  p.room_types = {"kitchen", "ballroom", "office"};
  try {
    Generate(p, &rng);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown room type 'ballroom'"), std::string::npos)
        << e.what();
  }
  p = Procedural(13);
  EXPECT_THROW(Generate(p, &rng), std::invalid_argument);
  p = Procedural(2);
  p.door_width_m = 0.5;
  EXPECT_THROW(Generate(p, &rng), std::invalid_argument);
  p = Procedural(4);
  p.min_tables_per_room = 6;  // six tables do not fit in every room
  p.max_tables_per_room = 6;
  try {
    Generate(p, &rng);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no valid home in 30 attempts"), std::string::npos)
        << e.what();
  }
}

TEST(ThesisApartmentTest, SevenLocationsRobotAtTheEntrance) {
  for (int seed = 0; seed < 20; ++seed) {
    Rng rng(seed);
    SceneParams p;
    p.generator = "thesis_apartment";
    const SceneSpec s = Generate(p, &rng);
    ASSERT_EQ(s.rooms.size(), 7u);
    EXPECT_EQ(RoomAt(s, s.robot_start.position()), 0);
    EXPECT_EQ(s.rooms[0].type, "entrance");
    EXPECT_TRUE(Connected(s));
    EXPECT_TRUE(Validate(s).empty()) << Validate(s).front();
    EXPECT_GE(s.tables.size(), 5u);
    for (const int room : {1, 2, 5, 6}) {  // living room, patio, kitchen, bedroom
      EXPECT_TRUE(std::any_of(s.tables.begin(), s.tables.end(),
                              [&](const Table& t) { return t.room == room; }))
          << s.rooms[room].type << ", seed " << seed;
    }
  }
}

TEST(HomePriorTest, BadPriorNamesFileLineAndKey) {
  const std::string path = ::testing::TempDir() + "/bad_prior.yaml";
  std::ofstream(path)
      << "table_kinds:\n  desk: {length: [1, 2], width: [0.5, 0.6], height: [0.7, 0.8]}\n"
         "furniture_kinds:\n  sofa: {length: [1, 2], width: [0.5, 0.6], height: [0.7, 0.8]}\n"
         "room_types:\n  office:\n    tables: {count: [1, 1], kinds: [altar]}\n"
         "    groups: {office: 1}\n";
  try {
    HomePrior::Load(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_prior.yaml:7: key 'room_types.office.tables.kinds'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace seekbench::scenes
