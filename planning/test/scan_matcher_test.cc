// Scan matching against the map's walls and furniture.

#include "planning/scan_matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "planning/test/test_map.h"

namespace seekbench::planning {
namespace {

// A 6 x 4 m room with a sofa, an opening to a second room, and a table (legs: not in the
// segments, and not in the synthetic scan either).
PriorMap Room() {
  PriorMap m;
  m.walls = {{{0, 0}, {9, 0}}, {{9, 0}, {9, 4}},   {{9, 4}, {0, 4}},
             {{0, 4}, {0, 0}}, {{6, 0}, {6, 1.5}}, {{6, 2.5}, {6, 4}}};
  m.obstacles = {{Pose2{1.5, 3.4, 0}, 2.0, 0.8}};
  m.tables = {{"A", 0, Pose2{4, 1, 0}, 1.2, 0.6, 0.75}};
  return m;
}

// What a 360-beam laser at `pose` would measure against the segments.
LaserScan Cast(const std::vector<Segment2>& segs, const Pose2& pose) {
  return testing::CastScan(segs, pose, 360, 2 * M_PI, 10.0);
}

TEST(ScanMatcherTest, RecoversOdometryDrift) {
  const auto segs = LaserMapSegments(Room());
  EXPECT_EQ(segs.size(), 6u * 4 + 4);  // walls' faces and caps, the sofa's outline
  const Pose2 truth{3.0, 2.2, 0.4};
  const LaserScan scan = Cast(segs, truth);
  const Pose2 drifted{truth.x_m + 0.15, truth.y_m - 0.10, truth.yaw_rad + 0.05};
  const ScanMatchResult r =
      MatchScan(scan, Eigen::Isometry3d::Identity(), drifted, segs, ScanMatchParams{});
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_NEAR(r.pose.x_m, truth.x_m, 0.01);
  EXPECT_NEAR(r.pose.y_m, truth.y_m, 0.01);
  EXPECT_NEAR(r.pose.yaw_rad, truth.yaw_rad, 0.005);
  EXPECT_LT(r.rms_m, 0.01);
  EXPECT_GT(r.inliers, 100);
}

TEST(ScanMatcherTest, HonoursTheLaserMountAndRejectsWhatItCannotFit) {
  const auto segs = LaserMapSegments(Room());
  const Pose2 truth{7.5, 1.0, -0.3};
  // The laser 0.2 m ahead of the base centre: cast from there.
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  X_BL.translation() = Eigen::Vector3d(0.2, 0, 0.3);
  const Pose2 laser{truth.x_m + 0.2 * std::cos(truth.yaw_rad),
                    truth.y_m + 0.2 * std::sin(truth.yaw_rad), truth.yaw_rad};
  const ScanMatchResult r =
      MatchScan(Cast(segs, laser), X_BL, Pose2{7.42, 1.06, -0.27}, segs, ScanMatchParams{});
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_NEAR(r.pose.x_m, truth.x_m, 0.01);
  EXPECT_NEAR(r.pose.yaw_rad, truth.yaw_rad, 0.005);
  // Nothing in range: no correction, and it says why.
  LaserScan empty = Cast(segs, laser);
  for (auto& x : empty.ranges_m) x = static_cast<float>(empty.range_max_m);
  const ScanMatchResult none = MatchScan(empty, X_BL, truth, segs, ScanMatchParams{});
  EXPECT_FALSE(none.ok);
  EXPECT_NE(none.reason.find("too few"), std::string::npos);
  EXPECT_EQ(none.pose.x_m, truth.x_m);
  EXPECT_THROW(MatchScan(empty, X_BL, truth, {}, ScanMatchParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace seekbench::planning
