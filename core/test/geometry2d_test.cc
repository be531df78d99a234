#include "core/geometry2d.h"

#include <gtest/gtest.h>

#include <cmath>

namespace seekbench {
namespace {

TEST(Geometry2dTest, ClosestPointOnASegmentIsClampedToItsEnds) {
  const Eigen::Vector2d a(0, 0), b(2, 0);
  EXPECT_TRUE(ClosestPointOnSegment(Eigen::Vector2d(1, 3), a, b).isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(ClosestPointOnSegment(Eigen::Vector2d(-1, 1), a, b).isApprox(a));
  EXPECT_TRUE(ClosestPointOnSegment(Eigen::Vector2d(5, -1), a, b).isApprox(b));
  EXPECT_DOUBLE_EQ(DistanceToSegment(Eigen::Vector2d(5, 4), a, b), 5.0);
  // A segment without length is its point; 3D works the same.
  EXPECT_TRUE(ClosestPointOnSegment(Eigen::Vector2d(1, 1), a, a).isApprox(a));
  EXPECT_DOUBLE_EQ(DistanceToSegment(Eigen::Vector3d(1, 0, 2), Eigen::Vector3d(0, 0, 0),
                                     Eigen::Vector3d(2, 0, 0)),
                   2.0);
}

TEST(Geometry2dTest, OrientedRectangles) {
  const Pose2 centre{1.0, 2.0, M_PI / 2};  // 2 m long along +y, 1 m wide along x
  const Eigen::Vector2d uv = InRectFrame(centre, Eigen::Vector2d(1.0, 2.9));
  EXPECT_NEAR(uv.x(), 0.9, 1e-12);
  EXPECT_NEAR(uv.y(), 0.0, 1e-12);
  EXPECT_TRUE(InRect(centre, 2.0, 1.0, Eigen::Vector2d(1.4, 2.9)));
  EXPECT_FALSE(InRect(centre, 2.0, 1.0, Eigen::Vector2d(1.6, 2.9)));
  EXPECT_TRUE(InRect(centre, 2.0, 1.0, Eigen::Vector2d(1.6, 2.9), 0.2));
  EXPECT_DOUBLE_EQ(DistanceToRect(centre, 2.0, 1.0, Eigen::Vector2d(1.2, 2.5)), 0.0);
  EXPECT_NEAR(DistanceToRect(centre, 2.0, 1.0, Eigen::Vector2d(1.0, 4.0)), 1.0, 1e-12);
  EXPECT_NEAR(DistanceToRect(centre, 2.0, 1.0, Eigen::Vector2d(5.5, 6.0)), 5.0, 1e-12);
}

TEST(Geometry2dTest, SegmentsIntersectWhenTheyCrossOrTouch) {
  const Eigen::Vector2d a(0, 0), b(2, 0);
  EXPECT_TRUE(SegmentsIntersect(a, b, Eigen::Vector2d(1, -1), Eigen::Vector2d(1, 1)));
  EXPECT_FALSE(SegmentsIntersect(a, b, Eigen::Vector2d(3, -1), Eigen::Vector2d(3, 1)));
  EXPECT_FALSE(SegmentsIntersect(a, b, Eigen::Vector2d(0, 1), Eigen::Vector2d(2, 1)));  // parallel
  EXPECT_TRUE(SegmentsIntersect(a, b, Eigen::Vector2d(2, 0), Eigen::Vector2d(2, 3)));   // touching
  EXPECT_TRUE(
      SegmentsIntersect(a, b, Eigen::Vector2d(1, 0), Eigen::Vector2d(3, 0)));  // overlapping
  EXPECT_FALSE(SegmentsIntersect(a, b, Eigen::Vector2d(3, 0), Eigen::Vector2d(4, 0)));  // collinear
}

}  // namespace
}  // namespace seekbench
