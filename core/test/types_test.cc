#include "core/types.h"

#include <gtest/gtest.h>

#include <cmath>

namespace seekbench {
namespace {

TEST(TypesTest, WrapAngle) {
  EXPECT_NEAR(WrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(0.3), 0.3, 1e-12);
}

TEST(TypesTest, IntrinsicsFromFovy) {
  const auto k = CameraIntrinsics::FromFovy(640, 480, 45.0 * M_PI / 180.0);
  EXPECT_NEAR(k.fy, 240.0 / std::tan(22.5 * M_PI / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(k.fx, k.fy);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
}

TEST(TypesTest, Pose2ToIsometry) {
  const Pose2 p{1.0, 2.0, M_PI / 2};
  const Eigen::Vector3d q = p.ToIsometry() * Eigen::Vector3d(1, 0, 0);
  EXPECT_NEAR(q.x(), 1.0, 1e-12);
  EXPECT_NEAR(q.y(), 3.0, 1e-12);
}

}  // namespace
}  // namespace seekbench
