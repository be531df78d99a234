#include "perception/table_detection.h"

#include <gtest/gtest.h>

#include "core/rng.h"

namespace seekbench::perception {
namespace {

void AddRect(PointCloud* c, Eigen::Vector2d centre, double yaw, double l, double w, double z,
             double step, Rng* rng) {
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  for (double u = -l / 2; u <= l / 2; u += step)
    for (double v = -w / 2; v <= w / 2; v += step)
      c->points.emplace_back(centre.x() + cy * u - sy * v + rng->Normal(0, 0.002),
                             centre.y() + sy * u + cy * v + rng->Normal(0, 0.002),
                             z + rng->Normal(0, 0.002));
}

TEST(TableDetectionTest, FindsTablesBetweenTheHeightsAndSplitsOnePlane) {
  Rng rng(3);
  PointCloud c;
  AddRect(&c, {0, 0}, 0.3, 1.2, 0.6, 0.75, 0.005, &rng);        // a table
  AddRect(&c, {3, 0}, 0.0, 0.8, 0.8, 0.75, 0.005, &rng);        // another, same height
  AddRect(&c, {0, 3}, 1.2, 1.0, 0.5, 0.45, 0.005, &rng);        // a coffee table
  AddRect(&c, {2, 3}, 0.0, 1.0, 0.4, 1.40, 0.005, &rng);        // a shelf: too high
  AddRect(&c, {1.5, 1.5}, 0.0, 6.0, 6.0, 0.0, 0.02, &rng);      // the floor
  AddRect(&c, {0.2, 0.1}, 0.0, 0.12, 0.12, 0.95, 0.005, &rng);  // a box top: too small
  const auto tables = DetectTables(c, TableDetectionParams{});
  ASSERT_EQ(tables.size(), 3u);
  EXPECT_NEAR(tables[0].height_m, 0.45, 0.005);
  EXPECT_NEAR(tables[0].length_m, 1.0, 0.03);
  EXPECT_NEAR(tables[0].width_m, 0.5, 0.03);
  EXPECT_NEAR(std::remainder(tables[0].yaw_rad - 1.2, M_PI), 0.0, 0.05);
  EXPECT_NEAR(tables[1].center_W.x(), 0.0, 0.02);
  EXPECT_NEAR(tables[1].length_m, 1.2, 0.03);
  EXPECT_NEAR(std::remainder(tables[1].yaw_rad - 0.3, M_PI), 0.0, 0.05);
  EXPECT_NEAR(tables[1].area_m2, 0.72, 0.05);
  EXPECT_NEAR(tables[2].center_W.x(), 3.0, 0.02);
  EXPECT_GE(tables[2].hull_W.size(), 4u);

  std::vector<TableRegion> known(2);
  known[0].center_W = {3.1, 0.1};
  known[1].center_W = {0, 0};
  EXPECT_EQ(AssociateTable(tables[1], known), 1);
  EXPECT_EQ(AssociateTable(tables[2], known), 0);
  EXPECT_EQ(AssociateTable(tables[0], known), -1);  // 0.45 m: no known table that low
}

TEST(TableDetectionTest, DegenerateInputGivesNoTables) {
  EXPECT_TRUE(DetectTables(PointCloud{}, TableDetectionParams{}).empty());
  PointCloud nan;
  nan.points.assign(1000, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  EXPECT_TRUE(DetectTables(nan, TableDetectionParams{}).empty());
  // A wall: vertical, so no table even where it crosses the height band.
  Rng rng(4);
  PointCloud wall;
  for (double y = 0; y < 2; y += 0.005)
    for (double z = 0; z < 2; z += 0.005) wall.points.emplace_back(1.0, y, z);
  EXPECT_TRUE(DetectTables(wall, TableDetectionParams{}).empty());
}

TEST(TableDetectionTest, InvalidParametersFailLoudly) {
  TableDetectionParams p;
  p.max_height_m = 0.3;
  EXPECT_THROW(DetectTables(PointCloud{}, p), std::invalid_argument);
  p = {};
  p.leaf_m = 0;
  EXPECT_THROW(p.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace seekbench::perception
