#include "sim/sensors.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "sim/test/sim_fixture.h"

namespace seekbench::sim {
namespace {

TEST(DepthNoiseTest, InvalidOutsideRangeAndGrowsWithDistance) {
  DepthNoiseParams p;
  Rng rng(1);
  DepthImage d;
  d.width = 1000;
  d.height = 2;
  d.depth_m.assign(2000, 1.0f);
  for (int i = 1000; i < 2000; ++i) d.depth_m[i] = 4.0f;
  d.depth_m[0] = 0.3f;
  d.depth_m[1] = 5.0f;
  ApplyDepthNoise(p, 525.0, &d, &rng);
  EXPECT_EQ(d.depth_m[0], 0.0f);
  EXPECT_EQ(d.depth_m[1], 0.0f);
  auto spread = [&](int from, int to, double mean) {
    double s = 0;
    int n = 0;
    for (int i = from; i < to; ++i) {
      if (d.depth_m[i] > 0) s += (d.depth_m[i] - mean) * (d.depth_m[i] - mean), ++n;
    }
    return std::sqrt(s / n);
  };
  EXPECT_LT(spread(2, 1000, 1.0), 0.01);
  EXPECT_GT(spread(1000, 2000, 4.0), 0.02);
}

TEST(BaseLaserTest, SeesWallsNotTheRobot) {
  testing::SceneFixture f;
  f.world->SetBasePose(Pose2{2.0, 3.0, 0.0});
  Rng rng(2);
  LaserParams p;
  p.range_sigma_m = 0.0;
  const Eigen::Isometry3d X_WL =
      f.world->BasePose().ToIsometry() * robots::BaseLaserInBase(f.robot);
  const LaserScan s = CastScan(*f.world, X_WL, p, 0.0, &rng);
  ASSERT_EQ(s.ranges_m.size(), 1081u);
  // Straight back (-x) is outside the 270 degree fan; straight left (+y) sees the wall at
  // y = 5.95 unless table A/B is in the way: check the right-hand wall at y = 0.05 instead.
  const int right =
      static_cast<int>(std::lround((-M_PI / 2 - s.angle_min_rad) / s.angle_increment_rad));
  EXPECT_NEAR(s.ranges_m[right], 3.0 - 0.05, 0.01);
  for (float r : s.ranges_m) EXPECT_GT(r, 0.1f);  // never its own body
}

// CastScan skips geoms no beam can reach; its ranges must be exactly mj_ray's for every beam,
// for the base laser and for tilted scan planes, across the home.
TEST(BaseLaserTest, RangesEqualAnMjRayPerBeam) {
  testing::SceneFixture f(0, 160, 120, 4);
  LaserParams p;
  p.range_sigma_m = 0.0;
  const mjtByte groups[mjNGROUP] = {1, 1, 0, 0, 0, 0};
  Rng poses(7);
  int compared = 0, hits = 0;
  for (int k = 0; k < 12; ++k) {
    f.world->SetBasePose(
        Pose2{poses.Uniform(0.5, 7.5), poses.Uniform(0.5, 5.5), poses.Uniform(-M_PI, M_PI)});
    const double tilt = k % 3 == 0 ? 0.0 : poses.Uniform(-0.6, 0.6);
    const Eigen::Isometry3d X_WL =
        f.world->BasePose().ToIsometry() *
        (k % 3 == 0 ? robots::BaseLaserInBase(f.robot) : robots::TiltLaserInBase(f.robot, tilt));
    Rng rng(1);
    const LaserScan s = CastScan(*f.world, X_WL, p, 0.0, &rng);
    const mjtNum pnt[3] = {X_WL.translation().x(), X_WL.translation().y(), X_WL.translation().z()};
    for (std::size_t i = 0; i < s.ranges_m.size(); ++i) {
      const double a = s.angle_min_rad + i * s.angle_increment_rad;
      const Eigen::Vector3d dir = X_WL.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
      const mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
      int geom = -1;
      const double r = mj_ray(f.world->model(), f.world->data(), pnt, vec, groups, 1, -1, &geom);
      const float expected = r < 0 || r > p.range_max_m ? static_cast<float>(p.range_max_m + 1.0)
                                                        : static_cast<float>(r);
      ASSERT_EQ(s.ranges_m[i], expected) << "pose " << k << ", beam " << i;
      ++compared;
      hits += r >= 0;
    }
  }
  EXPECT_EQ(compared, 12 * 1081);
  EXPECT_GT(hits, compared / 2);
}

TEST(TiltingLaserTest, SweepYieldsLinesEvery25ms) {
  testing::SceneFixture f;
  f.world->SetBasePose(Pose2{2.0, 3.0, 0.0});
  TiltingLaser laser(f.robot, LaserParams{});
  laser.MoveToAndSweepAtSpeed(-0.3, 0.3, 1.0);
  Rng rng(3);
  std::vector<TiltScanLine> lines;
  for (int i = 0; i < 2500 && (laser.sweeping() || i == 0); ++i) {
    laser.Update(f.world.get(), &rng, &lines);
    f.world->Step(1);
  }
  EXPECT_FALSE(laser.sweeping());
  // 0.6 rad at 1 rad/s = 0.6 s at one line per 25 ms.
  EXPECT_NEAR(static_cast<double>(lines.size()), 24.0, 3.0);
  ASSERT_GE(lines.size(), 2u);
  EXPECT_NEAR(lines[1].scan.stamp_s - lines[0].scan.stamp_s, 0.025, 0.0021);
  EXPECT_LT(lines.front().tilt_rad, lines.back().tilt_rad);
}

TEST(OdometryTest, DriftGrowsWithDistanceAndIsSeeded) {
  OdometryParams p;
  Odometry a(Pose2{}, p), b(Pose2{}, p);
  Rng ra(4), rb(4);
  for (int i = 1; i <= 1000; ++i) {
    const Pose2 truth{0.01 * i, 0.0, 0.0};
    a.Update(truth, &ra);
    b.Update(truth, &rb);
  }
  EXPECT_EQ(a.estimate().x_m, b.estimate().x_m);
  const double err = std::hypot(a.estimate().x_m - 10.0, a.estimate().y_m);
  EXPECT_GT(err, 1e-4);
  EXPECT_LT(err, 1.0);
}

}  // namespace
}  // namespace seekbench::sim
