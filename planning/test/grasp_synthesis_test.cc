#include "planning/grasp_synthesis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/arm_collision.h"
#include "planning/grasp_planner.h"
#include "planning/test/test_map.h"

namespace seekbench::planning {
namespace {

constexpr double kTable = 0.75;

// An upright cylinder's side and top cap on the table at (x, y), every 5 mm.
std::vector<Eigen::Vector3d> Cylinder(double x, double y, double radius, double height) {
  std::vector<Eigen::Vector3d> out;
  const int around = static_cast<int>(std::ceil(2 * M_PI * radius / 0.005));
  for (double z = kTable; z <= kTable + height + 1e-9; z += 0.005) {
    for (int k = 0; k < around; ++k) {
      const double a = 2 * M_PI * k / around;
      out.emplace_back(x + radius * std::cos(a), y + radius * std::sin(a), z);
    }
  }
  for (double r = 0; r < radius; r += 0.005) {
    const int n = std::max(1, static_cast<int>(std::ceil(2 * M_PI * r / 0.005)));
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * k / n;
      out.emplace_back(x + r * std::cos(a), y + r * std::sin(a), kTable + height);
    }
  }
  return out;
}

std::vector<Eigen::Vector3d> Box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
  return BoxSurfacePoints(centre, size, 0.0, 0.005);
}

struct GraspSynthesisTest : ::testing::Test {
  robots::ShellyParams robot;
  GraspParams params;
  GraspRejections why;
};

TEST_F(GraspSynthesisTest, ATopGraspClosesAcrossTheBoxAtItsCentreBelowTheTop) {
  // 4 cm along x, 8 cm along y, 10 cm tall.
  const Eigen::Vector3d centre(1.0, 2.0, kTable + 0.05);
  const auto points = Box(centre, {0.04, 0.08, 0.10});
  // Heading +y: the fingers close along x, across the 4 cm.
  const auto g =
      EvaluateGrasp(points, centre, kTable, M_PI / 2, M_PI / 2, 0.0, robot, params, false, &why);
  ASSERT_TRUE(g) << why.Describe();
  EXPECT_NEAR(g->width_m, 0.04, 1e-9);
  EXPECT_NEAR(g->tip_W.x(), 1.0, 1e-9);
  EXPECT_NEAR(g->tip_W.y(), 2.0, 1e-9);
  EXPECT_NEAR(g->tip_W.z(), kTable + 0.10 - params.max_depth_m, 1e-9);
  EXPECT_GE(g->contacts, params.min_contact_points);
  // The gripper frame's x points down, its y (the closing axis) along x.
  EXPECT_TRUE(g->Approach().isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
  EXPECT_TRUE((g->X_WG().linear().col(1)).cwiseAbs().isApprox(Eigen::Vector3d::UnitX(), 1e-9));
  // Heading +x, across the 8 cm: still inside the 10.4 cm opening; a 12 cm box is not.
  EXPECT_NEAR(EvaluateGrasp(points, centre, kTable, 0.0, M_PI / 2, 0.0, robot, params, false, &why)
                  ->width_m,
              0.08, 1e-9);
  const auto wide = Box(centre, {0.12, 0.12, 0.10});
  EXPECT_FALSE(EvaluateGrasp(wide, centre, kTable, 0.0, M_PI / 2, 0.0, robot, params, false, &why));
  EXPECT_EQ(why.too_wide, 1);
  // The magic grasp takes any width.
  EXPECT_TRUE(EvaluateGrasp(wide, centre, kTable, 0.0, M_PI / 2, 0.0, robot, params, true, &why));
}

TEST_F(GraspSynthesisTest, ABoxTooWideEverywhereHasNoGraspAndItsCornersSlip) {
  const Eigen::Vector3d centre(1.0, 2.0, kTable + 0.05);
  const auto sites =
      SynthesizeGrasps(Box(centre, {0.14, 0.12, 0.10}), centre, kTable, robot, params, false, &why);
  EXPECT_TRUE(sites.empty());
  EXPECT_GT(why.too_wide, 0);
  // Pinching a corner: the contacts' extremes slant at 45 degrees.
  EXPECT_GT(why.slips, 0) << why.Describe();
}

TEST_F(GraspSynthesisTest, AMugTooWideForTheFingersIsGraspedByItsHandle) {
  // A 12 cm body and a 1.2 cm thick handle sticking out 4 cm along +x, 6 cm tall.
  const Eigen::Vector3d centre(1.0, 2.0, kTable + 0.05);
  auto points = Cylinder(1.0, 2.0, 0.06, 0.10);
  const auto handle = Box({1.08, 2.0, kTable + 0.05}, {0.04, 0.012, 0.06});
  points.insert(points.end(), handle.begin(), handle.end());
  const auto sites = SynthesizeGrasps(points, centre, kTable, robot, params, false, &why);
  ASSERT_FALSE(sites.empty()) << why.Describe();
  for (const GraspSite& g : sites) {
    EXPECT_LE(g.width_m, GripperOpening(robot, params));
    // On the handle, never the body.
    EXPECT_GT(g.tip_W.x(), 1.0 + 0.055)
        << g.azimuth_rad << " " << g.pitch_rad << " " << g.tip_W.transpose() << " w " << g.width_m;
    EXPECT_NEAR(g.tip_W.y(), 2.0, 0.04);
  }
  // Best: from above, closing across the handle's 1.2 cm.
  EXPECT_DOUBLE_EQ(sites.front().pitch_rad, M_PI / 2);
  EXPECT_NEAR(sites.front().width_m, 0.012, 0.001);
  EXPECT_NEAR(sites.front().offset_m, 0.08, 0.02);
}

TEST_F(GraspSynthesisTest, ASideGraspClosesPastTheWidestPartAndClearsTheTable) {
  const Eigen::Vector3d centre(1.0, 2.0, kTable + 0.12);
  const auto bottle = Cylinder(1.0, 2.0, 0.035, 0.24);
  const auto sites = SynthesizeGrasps(bottle, centre, kTable, robot, params, false, &why);
  int side = 0;
  for (const GraspSite& g : sites) {
    if (g.pitch_rad > 1e-9) continue;
    ++side;
    // The tips past the axis, so the fingers close on the widest chord.
    EXPECT_GT((g.tip_W - centre).head<2>().dot(g.Approach().head<2>()), 0.0);
    EXPECT_NEAR(g.width_m, 0.07, 0.002);
    // The palm, 2 cm below the tips' height, clears the table.
    EXPECT_GE(g.tip_W.z() - robot.hand_half_m.z(), kTable + params.table_clearance_m - 1e-9);
  }
  EXPECT_EQ(side, params.directions);
  // Too shallow to reach past the widest part: no side grasp.
  GraspParams shallow = params;
  shallow.max_depth_m = 0.02;
  GraspRejections w;
  EXPECT_FALSE(EvaluateGrasp(bottle, centre, kTable, 0.0, 0.0, 0.0, robot, shallow, false, &w));
  EXPECT_EQ(w.short_of_widest, 1) << w.Describe();
}

TEST_F(GraspSynthesisTest, AFlatObjectIsTooLowForASideGrasp) {
  const Eigen::Vector3d centre(1.0, 2.0, kTable + 0.01);
  const auto phone = Box(centre, {0.15, 0.07, 0.02});
  EXPECT_FALSE(
      EvaluateGrasp(phone, centre, kTable, M_PI / 2, 0.0, 0.0, robot, params, false, &why));
  EXPECT_EQ(why.too_low, 1);
  // From above, the tips stop above the table.
  const auto top =
      EvaluateGrasp(phone, centre, kTable, 0.0, M_PI / 2, 0.0, robot, params, false, &why);
  ASSERT_TRUE(top) << why.Describe();
  EXPECT_GE(top->tip_W.z(), kTable + params.table_clearance_m - 1e-9);
}

TEST(GraspPlanTest, ABottleBeyondATopGraspsReachIsGraspedFromTheSide) {
  const PriorMap map = testing::TwoRoomMap();  // table A: (2, 3.2), 1.2 x 0.6, against a wall
  const OccupancyGrid grid(map, GridParams{});
  const robots::ShellyParams robot;
  const GraspParams params;
  GraspTarget bottle;
  bottle.centroid_W = Eigen::Vector3d(2.0, 3.25, kTable + 0.12);
  bottle.footprint_m = Eigen::Vector2d(0.07, 0.07);
  bottle.top_z_m = kTable + 0.24;
  bottle.height_m = 0.24;
  bottle.points_W = Cylinder(2.0, 3.25, 0.035, 0.24);
  GraspParams top_only = params;
  top_only.pitches = 1;
  const GraspPlan top = PlanGrasps(bottle, grid, robot, Eigen::Vector2d(2, 1), top_only);
  EXPECT_TRUE(top.candidates.empty());
  EXPECT_FALSE(top.ungraspable);
  EXPECT_NE(top.reason.find("out of the arm's reach"), std::string::npos) << top.reason;
  const GraspPlan plan = PlanGrasps(bottle, grid, robot, Eigen::Vector2d(2, 1), params);
  ASSERT_FALSE(plan.candidates.empty()) << plan.reason;
  for (const GraspCandidate& c : plan.candidates) {
    EXPECT_LT(c.site.pitch_rad, M_PI / 2);
    EXPECT_GT(c.manipulability, 0.0);
    const GraspWaypoints w = GraspArmWaypoints(c.site, c.base, robot, params);
    ASSERT_TRUE(w.ok);
    // The arm puts the finger tips at the site.
    const Eigen::Vector3d tip =
        c.base.ToIsometry() * robots::ArmForwardKinematics(robot, w.grasp).translation();
    EXPECT_LT((tip - c.site.tip_W).norm(), 1e-6);
  }
  // Cheapest first.
  for (std::size_t i = 1; i < plan.candidates.size(); ++i) {
    EXPECT_LE(plan.candidates[i - 1].cost, plan.candidates[i].cost);
  }
}

// A lamp on a table's near edge: a 24 cm shade from 9 to 29 cm over a 2 cm stem. The fingers
// fit under the shade, but the forearm behind the hand, reaching down to a low table, would come
// up through it: no candidate takes that way in.
GraspTarget Lamp(double table_m, double shade_from_m) {
  GraspTarget lamp;
  const double top = shade_from_m + 0.20;
  lamp.centroid_W = Eigen::Vector3d(2.0, 3.0, table_m + 0.5 * top);
  lamp.footprint_m = Eigen::Vector2d(0.24, 0.24);
  lamp.top_z_m = table_m + top;
  lamp.height_m = top;
  lamp.points_W = Cylinder(2.0, 3.0, 0.01, top);
  for (auto& p : lamp.points_W) p.z() += table_m - kTable;
  for (const Eigen::Vector3d& p : Cylinder(2.0, 3.0, 0.12, 0.20)) {
    lamp.points_W.push_back(p + Eigen::Vector3d(0, 0, table_m - kTable + shade_from_m));
  }
  for (double r = 0.015; r < 0.12; r += 0.005) {
    for (double a = 0; a < 2 * M_PI; a += 0.005 / r) {
      lamp.points_W.emplace_back(2.0 + r * std::cos(a), 3.0 + r * std::sin(a),
                                 table_m + shade_from_m);
    }
  }
  return lamp;
}

TEST(GraspPlanTest, NoCandidateTakesTheArmThroughTheObject) {
  const PriorMap map = testing::TwoRoomMap();  // table A: (2, 3.2), 1.2 x 0.6, against a wall
  const OccupancyGrid grid(map, GridParams{});
  const robots::ShellyParams robot;
  const GraspParams params;
  const GraspTarget lamp = Lamp(0.52, 0.09);  // a bedside table
  const GraspPlan plan = PlanGrasps(lamp, grid, robot, Eigen::Vector2d(2, 1), params);
  EXPECT_TRUE(plan.candidates.empty());
  EXPECT_NE(plan.reason.find("with the arm through the object"), std::string::npos) << plan.reason;
  // A bottle as tall on the same low table is taken, its arm clear of it all the way in.
  GraspTarget bottle = lamp;
  bottle.footprint_m = Eigen::Vector2d(0.07, 0.07);
  bottle.points_W = Cylinder(2.0, 3.0, 0.035, lamp.height_m);
  for (auto& p : bottle.points_W) p.z() += 0.52 - kTable;
  const GraspPlan taken = PlanGrasps(bottle, grid, robot, Eigen::Vector2d(2, 1), params);
  ASSERT_FALSE(taken.candidates.empty()) << taken.reason;
  ArmObstacles object;
  object.points_W = bottle.points_W;
  object.octree_resolution_m = params.object_cell_m;
  ArmCollisionChecker arm(robot, Pose2{}, object, 0.0);
  arm.SetGripper(robot.gripper_max_m);
  arm.SetArmOnly(true);
  for (const GraspCandidate& c : taken.candidates) {
    arm.SetBase(c.base);
    const GraspWaypoints w = GraspArmWaypoints(c.site, c.base, robot, params);
    ASSERT_TRUE(w.ok);
    for (const robots::ArmQ& q : w.way_in) EXPECT_TRUE(arm.Free(q, false)) << arm.Contact(q, false);
  }
}

}  // namespace
}  // namespace seekbench::planning
