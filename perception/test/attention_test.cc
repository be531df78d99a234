#include "perception/attention.h"

#include <gtest/gtest.h>

namespace seekbench::perception {
namespace {

// A camera at (x, 0, 1.3) looking along +x and tilted down by `tilt` rad.
Eigen::Isometry3d CameraAt(double x, double heading, double tilt) {
  // Optical frame: z forward, x right, y down. Start from looking along +x of the world.
  Eigen::Matrix3d R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) *
               Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()) * R;
  X.translation() = Eigen::Vector3d(x, 0, 1.3);
  return X;
}

TEST(AttentionTest, TableAheadIsInViewAndCropped) {
  TableRegion t;
  t.center_W = {1.2, 0};
  t.yaw_rad = M_PI / 2;  // long side across the view
  const CameraIntrinsics K = CameraIntrinsics::FromFovy(640, 480, 45 * M_PI / 180);
  const Attention a = AttendTable(t, K, CameraAt(0, 0, 0.6), AttentionParams{});
  EXPECT_TRUE(a.in_view);
  EXPECT_GE(a.contour_fraction, 0.9);
  EXPECT_NEAR(a.distance_m, std::hypot(1.2, 0.55), 1e-9);
  EXPECT_FALSE(a.roi.empty());
  EXPECT_LT(a.roi.area(), 640 * 480);
  EXPECT_GT(a.roi.area(), 640 * 480 / 10);
}

TEST(AttentionTest, TableBehindOrFarIsNotInView) {
  TableRegion t;
  t.center_W = {1.2, 0};
  const CameraIntrinsics K = CameraIntrinsics::FromFovy(640, 480, 45 * M_PI / 180);
  const Attention behind = AttendTable(t, K, CameraAt(0, M_PI, 0.6), AttentionParams{});
  EXPECT_FALSE(behind.in_view);
  EXPECT_EQ(behind.contour_fraction, 0.0);
  EXPECT_TRUE(behind.roi.empty());
  t.center_W = {3.5, 0};
  const Attention far = AttendTable(t, K, CameraAt(0, 0, 0.25), AttentionParams{});
  EXPECT_GE(far.contour_fraction, 0.8);
  EXPECT_FALSE(far.in_view);  // further than 2 m
  AttentionParams bad;
  bad.min_contour_fraction = 1.5;
  EXPECT_THROW(AttendTable(t, K, CameraAt(0, 0, 0), bad), std::invalid_argument);
}

}  // namespace
}  // namespace seekbench::perception
