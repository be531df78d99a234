#include "perception/tabletop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace seekbench::perception {
namespace {

// A synthetic cloud: a 1.2 x 0.6 table top at 0.75 m (yaw 0) centred at (2, 1), a floor,
// and two boxes standing on the top, with 2 mm noise.
PointCloud SyntheticTable(Rng* rng) {
  PointCloud c;
  auto add = [&](double x, double y, double z, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    c.points.emplace_back(x + rng->Normal(0, 0.002), y + rng->Normal(0, 0.002),
                          z + rng->Normal(0, 0.002));
    c.colors.emplace_back(r, g, b);
  };
  for (double x = 1.4; x <= 2.6; x += 0.005)
    for (double y = 0.7; y <= 1.3; y += 0.005) add(x, y, 0.75, 120, 80, 50);
  for (double x = 0.5; x <= 3.5; x += 0.02)
    for (double y = -0.5; y <= 2.5; y += 0.02) add(x, y, 0.0, 100, 100, 100);
  // Box 1: 0.20 x 0.10 x 0.15 at (1.8, 1.0); box 2: 0.08 x 0.08 x 0.10 at (2.3, 1.1).
  auto box = [&](double cx, double cy, double dx, double dy, double h, std::uint8_t r) {
    for (double x = cx - dx / 2; x <= cx + dx / 2; x += 0.004)
      for (double y = cy - dy / 2; y <= cy + dy / 2; y += 0.004) add(x, y, 0.75 + h, r, 20, 20);
    for (double x = cx - dx / 2; x <= cx + dx / 2; x += 0.004)
      for (double z = 0.76; z <= 0.75 + h; z += 0.004) add(x, cy - dy / 2, z, r, 20, 20);
  };
  box(1.8, 1.0, 0.20, 0.10, 0.15, 200);
  box(2.3, 1.1, 0.08, 0.08, 0.10, 50);
  return c;
}

TEST(TabletopTest, FindsPlaneAndTwoObjects) {
  Rng rng(1);
  const PointCloud c = SyntheticTable(&rng);
  TableRegion t;
  t.center_W = Eigen::Vector2d(2.0, 1.0);
  t.height_m = 0.73;  // the prior is 2 cm off
  const TabletopResult r = SegmentTabletop(c, t, TabletopParams{});
  ASSERT_TRUE(r.plane_found);
  EXPECT_NEAR(r.plane_height_m, 0.75, 0.003);
  ASSERT_EQ(r.objects.size(), 2u);
  const auto& big = r.objects[0].num_points > r.objects[1].num_points ? r.objects[0] : r.objects[1];
  EXPECT_NEAR(big.extent_m.x(), 0.20, 0.02);
  EXPECT_NEAR(big.extent_m.y(), 0.10, 0.02);
  EXPECT_NEAR(big.extent_m.z(), 0.15, 0.01);
  EXPECT_NEAR(big.centroid_W.x(), 1.8, 0.01);
  EXPECT_NEAR(big.mean_rgb.x(), 200.0 / 255.0, 0.01);
}

TEST(TabletopTest, NoPlaneWhenTheTableIsNotInView) {
  Rng rng(2);
  const PointCloud c = SyntheticTable(&rng);
  TableRegion t;
  t.center_W = Eigen::Vector2d(8.0, 8.0);
  const TabletopResult r = SegmentTabletop(c, t, TabletopParams{});
  EXPECT_FALSE(r.plane_found);
  EXPECT_TRUE(r.objects.empty());
}

TEST(TabletopTest, TouchingObjectsAreOneClusterFlaggedMerged) {
  Rng rng(5);
  PointCloud c;
  for (double x = 1.4; x <= 2.6; x += 0.005)
    for (double y = 0.7; y <= 1.3; y += 0.005) c.points.emplace_back(x, y, 0.75);
  // A row of three 0.2 m boxes side by side: 0.6 m of touching objects.
  for (double x = 1.6; x <= 2.2; x += 0.004)
    for (double y = 0.9; y <= 1.1; y += 0.004) c.points.emplace_back(x, y, 0.85);
  TableRegion t;
  t.center_W = Eigen::Vector2d(2.0, 1.0);
  const TabletopResult r = SegmentTabletop(c, t, TabletopParams{});
  ASSERT_TRUE(r.plane_found);
  ASSERT_EQ(r.objects.size(), 1u);
  EXPECT_TRUE(r.objects[0].merged);
}

// A lamp seen from above: its shade's side and top, its stem's near side below, and between
// them the part the shade hides (3 cm of stem). One object, not a floating shade and a stem
// too small to keep; a box beside the stem but clear of the shade stays apart.
TEST(TabletopTest, AShadeSeenApartFromItsStemIsOneObject) {
  PointCloud c;
  for (double x = 1.4; x <= 2.6; x += 0.005)
    for (double y = 0.7; y <= 1.3; y += 0.005) c.points.emplace_back(x, y, 0.75);
  const double cx = 2.0, cy = 1.0;
  // The shade: a 12 cm disc on top at 1.05 m, its near half side from 0.93 to 1.05 m.
  for (double r = 0; r <= 0.06; r += 0.004)
    for (double a = 0; a < 2 * M_PI; a += 0.004 / std::max(r, 0.004))
      c.points.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a), 1.05);
  for (double a = M_PI; a < 2 * M_PI; a += 0.06)
    for (double z = 0.93; z <= 1.05; z += 0.004)
      c.points.emplace_back(cx + 0.06 * std::cos(a), cy + 0.06 * std::sin(a), z);
  // The stem, 1.6 cm across, seen from 0.76 to 0.90 m: 30 points, under the min cluster size.
  for (double a = M_PI; a < 2 * M_PI; a += M_PI / 5)
    for (double z = 0.76; z <= 0.90; z += 0.025)
      c.points.emplace_back(cx + 0.008 * std::cos(a), cy + 0.008 * std::sin(a), z);
  // A box standing 10 cm off the stem, outside the shade's footprint.
  for (double x = 2.12; x <= 2.18; x += 0.004)
    for (double y = 0.97; y <= 1.03; y += 0.004) c.points.emplace_back(x, y, 0.85);
  TableRegion t;
  t.center_W = Eigen::Vector2d(2.0, 1.0);
  TabletopParams p;
  const TabletopResult r = SegmentTabletop(c, t, p);
  ASSERT_TRUE(r.plane_found);
  ASSERT_EQ(r.objects.size(), 2u);
  const auto& lamp = r.objects[0].extent_m.z() > r.objects[1].extent_m.z() ? r.objects[0] : r.objects[1];
  EXPECT_NEAR(lamp.extent_m.z(), 0.30, 0.005);
  EXPECT_NEAR(lamp.centroid_W.x(), cx, 0.01);
  EXPECT_NEAR(lamp.centroid_W.y(), cy, 0.01);
  double lowest = 1e9;
  for (const auto& q : lamp.points_W) lowest = std::min(lowest, static_cast<double>(q.z()));
  EXPECT_LT(lowest, 0.77);  // the stem's points are the lamp's
  // Without the rule the shade floats alone and the stem is lost.
  p.floating_m = 1.0;
  const TabletopResult apart = SegmentTabletop(c, t, p);
  ASSERT_EQ(apart.objects.size(), 2u);
  for (const auto& o : apart.objects) EXPECT_LT(o.num_points, lamp.num_points);
}

TEST(TabletopTest, DegenerateInputIsDefined) {
  TableRegion t;
  EXPECT_FALSE(SegmentTabletop(PointCloud{}, t, TabletopParams{}).plane_found);
  // A table seen edge-on: a thin line of points at the top's height.
  PointCloud edge;
  for (double y = -0.3; y <= 0.3; y += 0.002) edge.points.emplace_back(0.6, y, 0.75);
  const TabletopResult r = SegmentTabletop(edge, t, TabletopParams{});
  EXPECT_TRUE(r.objects.empty());
  TabletopParams bad;
  bad.plane_inlier_m = 0.5;
  EXPECT_THROW(SegmentTabletop(edge, t, bad), std::invalid_argument);
}

}  // namespace
}  // namespace seekbench::perception
