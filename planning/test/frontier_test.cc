#include "planning/frontier.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/test/test_map.h"

namespace seekbench::planning {
namespace {

// The two-room map without its tables: what `prior_map: rooms` gives the agent.
PriorMap RoomsOnly() {
  PriorMap m = testing::TwoRoomMap();
  m.tables.clear();
  m.complete = false;
  return m;
}

// The camera at `from` sees every point of room a, up to its walls' faces (0.05 m thick, so
// 0.05 m inside the lines), on rays fanning out from it.
void SeeRoomA(OccupancyGrid* g, const Eigen::Vector2d& from) {
  std::vector<Eigen::Vector2d> ends;
  for (double x = 0.06; x < 4.95; x += 0.05) {
    for (double y = 0.06; y < 3.95; y += 0.05) ends.emplace_back(x, y);
  }
  g->MarkSeen(from, ends);
}

TEST(FrontierTest, NothingSeenIsNoFrontierAndAFullMapHasNone) {
  const OccupancyGrid unseen(RoomsOnly(), GridParams{});
  EXPECT_TRUE(FindFrontiers(unseen, {2.5, 2.0}, {}, FrontierParams{}).empty());
  const OccupancyGrid full(testing::TwoRoomMap(), GridParams{});
  EXPECT_TRUE(full.Known(full.ToCell({7.0, 2.0})));
  EXPECT_TRUE(FindFrontiers(full, {2.5, 2.0}, {}, FrontierParams{}).empty());
}

TEST(FrontierTest, HavingSeenOneRoomTheFrontierIsItsDoor) {
  OccupancyGrid g(RoomsOnly(), GridParams{});
  EXPECT_FALSE(g.Known(g.ToCell({2.5, 2.0})));
  SeeRoomA(&g, {2.5, 2.0});
  // Seeing room a marks its cells known, walls included, and nothing of room b.
  EXPECT_TRUE(g.Known(g.ToCell({1.0, 1.0})));
  EXPECT_FALSE(g.Known(g.ToCell({7.0, 2.0})));
  const auto frontiers = FindFrontiers(g, {1.0, 1.0}, {}, FrontierParams{});
  ASSERT_EQ(frontiers.size(), 1u);
  const Frontier& f = frontiers.front();
  EXPECT_NEAR(f.goal_W.y(), 2.0, 0.5);
  EXPECT_GT(f.goal_W.x(), 4.5);  // at the doorway, where room a ends
  EXPECT_LT(f.goal_W.x(), 5.0);
  EXPECT_GE(f.cells, 15);  // the whole 1 m opening, not only where the robot's centre fits
  EXPECT_GT(f.unknown_dir.x(), 0.7);  // the unknown lies beyond, in room b
  EXPECT_GT(f.distance_m, 3.5);
  // Given up on, it is skipped.
  EXPECT_TRUE(FindFrontiers(g, {1.0, 1.0}, {f.goal_W}, FrontierParams{}).empty());
  EXPECT_TRUE(NearFrontier(g, f.goal_W, 0.1));
  EXPECT_FALSE(NearFrontier(g, {1.0, 1.0}, 0.3));
}

TEST(FrontierTest, AFoundTableBecomesAnObstacleWithItsInflation) {
  OccupancyGrid g(RoomsOnly(), GridParams{});
  const Eigen::Vector2i centre = g.ToCell({2.0, 1.5}), beside = g.ToCell({2.0, 2.05});
  EXPECT_FALSE(g.Free(centre));  // unseen: a table top may stand there
  SeeRoomA(&g, {2.5, 2.0});
  ASSERT_TRUE(g.Free(centre));
  ASSERT_TRUE(g.Free(beside));
  const double before = g.Clearance(beside);
  g.AddObstacle(Pose2{2.0, 1.5, 0.0}, 1.2, 0.6);
  EXPECT_TRUE(g.Occupied(centre));
  EXPECT_TRUE(g.Known(centre));
  EXPECT_FALSE(g.Free(beside));  // 0.25 m from the edge: within the robot's radius
  EXPECT_LT(g.Clearance(beside), before);
  EXPECT_NEAR(g.Clearance(beside), 0.25, 0.06);
}

TEST(FrontierTest, CameraObstaclesStayWhereTheLaserPassesUnderThem) {
  OccupancyGrid g(RoomsOnly(), GridParams{});
  const Eigen::Vector2d top(2.0, 2.0);
  EXPECT_TRUE(g.AddCameraObstacles({top}));
  ASSERT_TRUE(g.SeenObstacle(g.ToCell(top)));
  EXPECT_FALSE(g.LaserObstacle(g.ToCell(top)));
  // A beam from (0.5, 2) to the wall at x = 5 crosses the cell: the mark stays.
  g.IntegrateScan({0.5, 2.0}, {Eigen::Vector2d(4.95, 2.0)}, {1});
  EXPECT_TRUE(g.SeenObstacle(g.ToCell(top)));
  EXPECT_TRUE(g.LaserCrossed(g.ToCell(top)));
  // Points the prior map explains (a wall) are not marked.
  EXPECT_FALSE(g.AddCameraObstacles({Eigen::Vector2d(0.02, 2.0)}));
}

}  // namespace
}  // namespace seekbench::planning
