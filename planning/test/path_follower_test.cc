#include "planning/path_follower.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/geometry2d.h"

namespace seekbench::planning {
namespace {

// Integrates the commanded twist (base frame) for dt, exactly as a perfect base would.
void Drive(Pose2* pose, const Command& c, double dt) {
  const double cs = std::cos(pose->yaw_rad), sn = std::sin(pose->yaw_rad);
  pose->x_m += (cs * c.vx_mps - sn * c.vy_mps) * dt;
  pose->y_m += (sn * c.vx_mps + cs * c.vy_mps) * dt;
  pose->yaw_rad = WrapAngle(pose->yaw_rad + c.wz_radps * dt);
}

TEST(PathFollowerTest, ReachesGoalWithinLimits) {
  FollowerParams p;
  PathFollower f(p);
  f.SetPath({{0, 0}, {2, 0}, {2, 2}}, M_PI / 2);
  Pose2 pose{0, 0, 0};
  const double dt = 0.05;
  double prev_speed = 0;
  int ticks = 0;
  for (; ticks < 2000 && !f.arrived(); ++ticks) {
    const Command c = f.Update(pose, dt);
    const double speed = std::hypot(c.vx_mps, c.vy_mps);
    EXPECT_LE(speed, p.max_speed_mps + 1e-9);
    EXPECT_LE(speed - prev_speed, p.max_accel_mps2 * dt + 1e-9);
    prev_speed = speed;
    Drive(&pose, c, dt);
  }
  ASSERT_TRUE(f.arrived());
  EXPECT_NEAR(pose.x_m, 2.0, p.goal_tolerance_m);
  EXPECT_NEAR(pose.y_m, 2.0, p.goal_tolerance_m);
  EXPECT_NEAR(pose.yaw_rad, M_PI / 2, p.yaw_tolerance_rad);
  EXPECT_LT(ticks * dt, 4.0 / p.max_speed_mps + 5.0);
}

// Carrying (SetFaceTravel), the base faces where it drives until the last metres, then turns to
// the goal's heading; otherwise it turns to the goal's heading from the start.
TEST(PathFollowerTest, FacingTravelTheBaseLeadsWithItsFrontUntilNearTheGoal) {
  for (const bool carrying : {false, true}) {
    PathFollower f(FollowerParams{});
    f.SetPath({{0, 0}, {3, 0}}, M_PI / 2);
    f.SetFaceTravel(carrying ? 0.8 : 0.0);
    Pose2 pose{0, 0, 0};
    const double dt = 0.05;
    double max_yaw_far = 0;
    for (int ticks = 0; ticks < 2000 && !f.arrived(); ++ticks) {
      const Command c = f.Update(pose, dt);
      Drive(&pose, c, dt);
      if (pose.x_m < 2.0) max_yaw_far = std::max(max_yaw_far, std::abs(pose.yaw_rad));
    }
    ASSERT_TRUE(f.arrived());
    EXPECT_NEAR(pose.yaw_rad, M_PI / 2, FollowerParams{}.yaw_tolerance_rad);
    if (carrying) {
      EXPECT_LT(max_yaw_far, 0.05);
    } else {
      EXPECT_GT(max_yaw_far, 1.0);
    }
  }
}

TEST(PathFollowerTest, AGuardedTurnGoesTheWayWhatStandsOutInFrontKeepsOffTheWall) {
  // The base faces +x with a wall 0.45 m to its left (y = 0.45, from x = -2 to 1); the path
  // leads back, slightly left. What it holds stands 0.55 m out in front: turning left to face
  // the travel would sweep it through the wall; guarded, the base turns right, the long way.
  const Eigen::Vector2d wall_a(-2.0, 0.45), wall_b(1.0, 0.45);
  auto crosses = [&](const Pose2& at) {
    const Eigen::Vector2d tip =
        at.position() + 0.55 * Eigen::Vector2d(std::cos(at.yaw_rad), std::sin(at.yaw_rad));
    return SegmentsIntersect(at.position(), tip, wall_a, wall_b);
  };
  const Eigen::Vector2d goal(-3.0, 0.3);
  for (const bool guarded : {false, true}) {
    PathFollower f(FollowerParams{});
    f.SetPath({{0, 0}, goal}, std::atan2(goal.y(), goal.x()));
    f.SetFaceTravel(0.8);
    if (guarded) f.SetTurnGuard([&](const Pose2& at) { return !crosses(at); });
    Pose2 pose{0, 0, 0};
    const double dt = 0.05;
    int ticks_crossing = 0;
    double min_yaw = 0;
    for (int ticks = 0; ticks < 2000 && !f.arrived(); ++ticks) {
      const Command c = f.Update(pose, dt);
      Drive(&pose, c, dt);
      ticks_crossing += crosses(pose);
      min_yaw = std::min(min_yaw, pose.yaw_rad);
    }
    ASSERT_TRUE(f.arrived());
    EXPECT_LT(std::abs(WrapAngle(pose.yaw_rad - std::atan2(goal.y(), goal.x()))),
              FollowerParams{}.yaw_tolerance_rad);
    if (guarded) {
      EXPECT_EQ(ticks_crossing, 0);
      EXPECT_LT(min_yaw, -M_PI / 2);  // it turned right, the long way round
    } else {
      EXPECT_GT(ticks_crossing, 0);  // the unguarded turn sweeps it through the wall
    }
  }
}

}  // namespace
}  // namespace seekbench::planning
