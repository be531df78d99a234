#include "planning/path_planner.h"

#include <gtest/gtest.h>

#include "planning/test/test_map.h"

namespace seekbench::planning {
namespace {

TEST(OccupancyGridTest, WallsAndTablesAreBlockedDoorIsFree) {
  const OccupancyGrid g(testing::TwoRoomMap(), GridParams{});
  EXPECT_FALSE(g.Free(g.ToCell({5.0, 0.5})));  // wall
  EXPECT_FALSE(g.Free(g.ToCell({2.0, 3.2})));  // table A
  EXPECT_TRUE(g.Free(g.ToCell({5.0, 2.0})));   // door centre
  EXPECT_TRUE(g.Free(g.ToCell({2.5, 1.5})));
  EXPECT_NEAR(g.Clearance(g.ToCell({2.5, 1.5})), 1.5 - 0.05, 0.08);
}

TEST(PathPlannerTest, RoutesThroughTheDoor) {
  const OccupancyGrid g(testing::TwoRoomMap(), GridParams{});
  const PlanResult r = PlanPath(g, {1.0, 1.0}, {9.0, 2.5}, PathPlanParams{});
  ASSERT_EQ(r.status, PlanStatus::kOk);
  EXPECT_GE(r.length_m, (Eigen::Vector2d(9.0, 2.5) - Eigen::Vector2d(1.0, 1.0)).norm());
  EXPECT_LT(r.length_m, 10.0);
  bool through_door = false;
  for (std::size_t i = 1; i < r.waypoints.size(); ++i) {
    EXPECT_TRUE(g.SegmentFree(r.waypoints[i - 1], r.waypoints[i]));
    const auto& a = r.waypoints[i - 1];
    const auto& b = r.waypoints[i];
    if ((a.x() - 5.0) * (b.x() - 5.0) <= 0) {
      const double y = a.y() + (b.y() - a.y()) * (5.0 - a.x()) / (b.x() - a.x());
      through_door = y > 1.5 && y < 2.5;
    }
  }
  EXPECT_TRUE(through_door);
}

TEST(OccupancyGridTest, FurnitureIsAnObstacle) {
  PriorMap m = testing::TwoRoomMap();
  EXPECT_TRUE(
      OccupancyGrid(m, GridParams{}).Free(OccupancyGrid(m, GridParams{}).ToCell({2.5, 1.5})));
  m.obstacles.push_back({Pose2{2.5, 1.5, 0.3}, 1.0, 0.6});
  const OccupancyGrid g(m, GridParams{});
  EXPECT_FALSE(g.Free(g.ToCell({2.5, 1.5})));
}

TEST(PathPlannerTest, BlockedGoalIsAnOutcomeNotAThrow) {
  const OccupancyGrid g(testing::TwoRoomMap(), GridParams{});
  EXPECT_EQ(PlanPath(g, {1.0, 1.0}, {2.0, 3.2}, PathPlanParams{}).status, PlanStatus::kGoalBlocked);
  EXPECT_EQ(PlanPath(g, {-3.0, 1.0}, {1.0, 1.0}, PathPlanParams{}).status,
            PlanStatus::kStartBlocked);
}

TEST(OccupancyGridTest, WallGapIsTheDistanceToTheNearestWallsFace) {
  const OccupancyGrid grid(testing::TwoRoomMap(), GridParams{});
  // The middle wall runs along x = 5 (0.1 m thick) from y = 0 to 1.5, and from 2.5 to 4.
  EXPECT_NEAR(grid.WallGap(Eigen::Vector2d(4.5, 1.0)), 0.45, 1e-9);
  EXPECT_NEAR(grid.WallGap(Eigen::Vector2d(5.0, 1.7)), 0.15, 1e-9);  // past the door's jamb
  EXPECT_LT(grid.WallGap(Eigen::Vector2d(5.02, 1.0)), 0.0);          // inside it
}

}  // namespace
}  // namespace seekbench::planning
