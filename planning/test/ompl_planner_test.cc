#include "planning/ompl_planner.h"

#include <gtest/gtest.h>

#include "planning/test/test_map.h"

namespace seekbench::planning {
namespace {

TEST(OmplPlannerTest, FindsTheDoorBetweenTheRoomsDeterministically) {
  const OccupancyGrid grid(testing::TwoRoomMap(), GridParams{});
  const Eigen::Vector2d start(1.0, 1.0), goal(9.0, 3.0);
  const PlanResult a = PlanPathOmpl(grid, start, goal, {});
  ASSERT_EQ(a.status, PlanStatus::kOk);
  EXPECT_TRUE(a.waypoints.front().isApprox(start));
  EXPECT_TRUE(a.waypoints.back().isApprox(goal));
  for (std::size_t i = 0; i + 1 < a.waypoints.size(); ++i) {
    EXPECT_TRUE(grid.SegmentFree(a.waypoints[i], a.waypoints[i + 1])) << i;
  }
  // Through the door at (5, 2): no shorter than the straight line, not much longer than A*.
  EXPECT_GE(a.length_m, (goal - start).norm());
  EXPECT_LT(a.length_m, 1.2 * PlanPath(grid, start, goal, {}).length_m);
  const PlanResult b = PlanPathOmpl(grid, start, goal, {});
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) EXPECT_EQ(a.waypoints[i], b.waypoints[i]);
  EXPECT_EQ(PlanPathOmpl(grid, Eigen::Vector2d(5.0, 0.5), goal, {}).status,
            PlanStatus::kStartBlocked);  // in the wall
}

}  // namespace
}  // namespace seekbench::planning
