#include "perception/cloud.h"

#include <gtest/gtest.h>

#include <limits>

namespace seekbench::perception {
namespace {

RgbdFrame FlatFrame(float depth) {
  RgbdFrame f;
  f.intrinsics = CameraIntrinsics::FromFovy(8, 6, 0.8);
  f.depth.width = 8;
  f.depth.height = 6;
  f.depth.depth_m.assign(48, depth);
  f.rgb.width = 8;
  f.rgb.height = 6;
  f.rgb.data.assign(144, 100);
  return f;
}

TEST(CloudTest, BackProjectsOntoThePlaneAtDepth) {
  RgbdFrame f = FlatFrame(2.0f);
  f.depth.depth_m[0] = 0.0f;  // no return
  const PointCloud c = DepthToCloud(f, Eigen::Isometry3d::Identity());
  ASSERT_EQ(c.points.size(), 47u);
  ASSERT_EQ(c.colors.size(), 47u);
  for (const auto& p : c.points) EXPECT_FLOAT_EQ(p.z(), 2.0f);
  // Pixel (u, v) = (7, 5) lies right and below the principal point.
  EXPECT_GT(c.points.back().x(), 0.0f);
  EXPECT_GT(c.points.back().y(), 0.0f);
}

TEST(CloudTest, StrideAndTransform) {
  const RgbdFrame f = FlatFrame(1.0f);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 5);
  const PointCloud c = DepthToCloud(f, X, 2);
  EXPECT_EQ(c.points.size(), 12u);
  for (const auto& p : c.points) EXPECT_FLOAT_EQ(p.z(), 6.0f);
  EXPECT_THROW(DepthToCloud(f, X, 0), std::invalid_argument);
}

TEST(CloudTest, RegionOfInterestPixelsAndInvalidDepth) {
  RgbdFrame f = FlatFrame(1.5f);
  f.depth.depth_m[2 * 8 + 3] = std::numeric_limits<float>::quiet_NaN();
  const PointCloud c = DepthToCloud(f, Eigen::Isometry3d::Identity(), 1, PixelRect{2, 1, 5, 4});
  ASSERT_EQ(c.points.size(), 8u);  // 3 x 3 less the NaN
  ASSERT_EQ(c.pixels.size(), 8u);
  EXPECT_EQ(c.width, 8);
  EXPECT_EQ(c.pixels.front(), 1 * 8 + 2);
  for (const auto& p : c.points) EXPECT_TRUE(p.allFinite());
  RgbdFrame nan = FlatFrame(std::numeric_limits<float>::quiet_NaN());
  EXPECT_TRUE(DepthToCloud(nan, Eigen::Isometry3d::Identity()).points.empty());
}

}  // namespace
}  // namespace seekbench::perception
