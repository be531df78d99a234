#include "planning/path_follower.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace seekbench::planning {
namespace {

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
    // Integrate the commanded twist (base frame) exactly as a perfect base would.
    const double cs = std::cos(pose.yaw_rad), sn = std::sin(pose.yaw_rad);
    pose.x_m += (cs * c.vx_mps - sn * c.vy_mps) * dt;
    pose.y_m += (sn * c.vx_mps + cs * c.vy_mps) * dt;
    pose.yaw_rad = WrapAngle(pose.yaw_rad + c.wz_radps * dt);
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
      const double cs = std::cos(pose.yaw_rad), sn = std::sin(pose.yaw_rad);
      pose.x_m += (cs * c.vx_mps - sn * c.vy_mps) * dt;
      pose.y_m += (sn * c.vx_mps + cs * c.vy_mps) * dt;
      pose.yaw_rad = WrapAngle(pose.yaw_rad + c.wz_radps * dt);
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

}  // namespace
}  // namespace seekbench::planning
