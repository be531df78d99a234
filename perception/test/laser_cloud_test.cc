#include "perception/laser_cloud.h"

#include <gtest/gtest.h>

#include <cmath>

namespace seekbench::perception {
namespace {

TEST(LaserCloudTest, SphericalRouteEqualsRotatingTheScanPlane) {
  for (double tilt : {-0.6, 0.0, 0.3}) {
    for (double phi : {-2.0, -0.5, 0.0, 1.1, 2.3}) {
      const Eigen::Vector3d direct = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()) *
                                     Eigen::Vector3d(2.0 * std::cos(phi), 2.0 * std::sin(phi), 0.0);
      const Eigen::Vector3d via = SphericalToCartesian(PolarToSpherical(2.0, phi, tilt));
      EXPECT_TRUE(via.isApprox(direct, 1e-9)) << tilt << " " << phi;
    }
  }
}

TEST(LaserCloudTest, LinesBecomeWorldPointsAndSkipNoReturn) {
  TiltScanLine line;
  line.tilt_rad = 0.5;  // tilted down
  line.scan.angle_min_rad = 0.0;
  line.scan.angle_increment_rad = 0.1;
  line.scan.range_max_m = 30.0;
  line.scan.ranges_m = {1.0f, 31.0f};
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  X_WM.translation() = Eigen::Vector3d(0, 0, 1.2);
  const PointCloud c = TiltLinesToCloud({line}, X_WM);
  ASSERT_EQ(c.points.size(), 1u);
  EXPECT_NEAR(c.points[0].z(), 1.2 - std::sin(0.5), 1e-6);
  EXPECT_NEAR(c.points[0].x(), std::cos(0.5), 1e-6);
}

}  // namespace
}  // namespace seekbench::perception
