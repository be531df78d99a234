#include "planning/grasp_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planning/test/test_map.h"

namespace seekbench::planning {
namespace {

struct GraspPlannerTest : ::testing::Test {
  PriorMap map = testing::TwoRoomMap();  // table A: centre (2, 3.2), 1.2 x 0.6, 0.75 high
  OccupancyGrid grid{map, GridParams{}};
  robots::ShellyParams robot;
  GraspParams params;

  static GraspTarget Object(double x, double y, double length, double width, double height,
                            double yaw = 0.0) {
    GraspTarget t;
    t.centroid_W = Eigen::Vector3d(x, y, 0.75 + 0.5 * height);
    t.footprint_m = Eigen::Vector2d(length, width);
    t.yaw_rad = yaw;
    t.top_z_m = 0.75 + height;
    t.height_m = height;
    return t;
  }
};

TEST_F(GraspPlannerTest, ACupNearTheEdgeIsGraspedFromTheFreeSideWithinReach) {
  const GraspTarget cup = Object(2.0, 3.05, 0.07, 0.07, 0.1);
  const GraspPlan plan = PlanGrasps(cup, grid, robot, Eigen::Vector2d(2.0, 1.0), params);
  ASSERT_FALSE(plan.candidates.empty()) << plan.reason;
  for (const GraspCandidate& c : plan.candidates) {
    EXPECT_TRUE(grid.Free(grid.ToCell(c.base.position())));
    // The base faces the grasp.
    const Eigen::Vector2d to = c.site.tip_W.head<2>() - c.base.position();
    EXPECT_NEAR(WrapAngle(std::atan2(to.y(), to.x()) - c.base.yaw_rad), 0.0, 1e-9);
  }
  const GraspCandidate& best = plan.candidates.front();
  EXPECT_LE(best.base.y_m,
            2.9 - robot.base_radius_m - params.base_clearance_m);  // not the wall side
  // A top grasp: the finger tips below the cup's top, above the table.
  EXPECT_DOUBLE_EQ(best.site.pitch_rad, M_PI / 2);
  const GraspWaypoints w = GraspArmWaypoints(best.site, best.base, robot, params);
  ASSERT_TRUE(w.ok);
  const Eigen::Vector3d tip =
      best.base.ToIsometry() * robots::ArmForwardKinematics(robot, w.grasp).translation();
  EXPECT_NEAR(tip.head<2>().x(), 2.0, 1e-6);
  EXPECT_NEAR(tip.y(), 3.05, 1e-6);
  EXPECT_NEAR(tip.z(), cup.top_z_m - 0.05, 1e-6);
  const Eigen::Vector3d above =
      best.base.ToIsometry() * robots::ArmForwardKinematics(robot, w.pregrasp).translation();
  EXPECT_NEAR(above.z(), cup.top_z_m - 0.05 + params.pregrasp_m, 1e-6);
}

// A wide table against the wall between the rooms: the object at its far corner is in the arm's
// reach only from the other room, through the wall, where the floor is free; no such base pose.
TEST_F(GraspPlannerTest, NoBasePoseReachesThroughAWall) {
  PriorMap against = map;
  against.tables.push_back({"C", 0, Pose2{4.5, 3.2, 0.0}, 0.9, 0.6, 0.75});
  const GraspTarget cup = Object(4.9, 3.45, 0.07, 0.07, 0.1);
  const GraspPlan plan =
      PlanGrasps(cup, OccupancyGrid{against, GridParams{}}, robot, Eigen::Vector2d(2, 1), params);
  for (const GraspCandidate& c : plan.candidates) EXPECT_LT(c.base.x_m, 5.0);
  // Without that wall, the other room's floor serves.
  PriorMap open = against;
  open.walls.erase(std::remove_if(open.walls.begin(), open.walls.end(),
                                  [](const MapWall& w) { return w.a.x() == 5 && w.a.y() == 2.5; }),
                   open.walls.end());
  const GraspPlan through =
      PlanGrasps(cup, OccupancyGrid{open, GridParams{}}, robot, Eigen::Vector2d(2, 1), params);
  EXPECT_TRUE(std::any_of(through.candidates.begin(), through.candidates.end(),
                          [](const GraspCandidate& c) { return c.base.x_m > 5.0; }));
  EXPECT_TRUE(OccupancyGrid(against, GridParams{})
                  .CrossesWall(Eigen::Vector2d(5.4, 3.4), Eigen::Vector2d(4.9, 3.45)));
  EXPECT_FALSE(OccupancyGrid(against, GridParams{})
                   .CrossesWall(Eigen::Vector2d(4.4, 2.4), Eigen::Vector2d(4.9, 3.45)));
}

TEST_F(GraspPlannerTest, ALongObjectIsApproachedAlongItsLengthSoTheFingersCloseAcrossIt) {
  // 20 x 4 cm along x near table A's +x end: only from that end is it narrow enough.
  const GraspTarget pen = Object(2.45, 3.05, 0.20, 0.04, 0.03);
  const GraspPlan plan = PlanGrasps(pen, grid, robot, Eigen::Vector2d(2.0, 1.0), params);
  ASSERT_FALSE(plan.candidates.empty()) << plan.reason;
  const GraspCandidate& best = plan.candidates.front();
  EXPECT_LT(best.site.width_m, 0.06);
  EXPECT_GE(best.base.x_m, 2.6 + robot.base_radius_m + params.base_clearance_m);
  EXPECT_LT(std::abs(std::cos(best.base.yaw_rad) + 1.0), 0.1);  // facing -x
  // Thin: the finger tips stay above the table.
  const GraspWaypoints w = GraspArmWaypoints(best.site, best.base, robot, params);
  ASSERT_TRUE(w.ok);
  const double tip_z =
      (best.base.ToIsometry() * robots::ArmForwardKinematics(robot, w.grasp).translation()).z();
  EXPECT_GE(tip_z, 0.75 + params.table_clearance_m - 1e-9);
}

TEST_F(GraspPlannerTest, AnArmThatTurnsItsFingersGraspsALongObjectFromItsSide) {
  // 20 x 4 cm along x in the middle of table A's near side: the 4-DOF arm would have to stand
  // on the table, in line with it, for its fingers to close across it.
  const GraspTarget pen = Object(2.0, 3.05, 0.20, 0.04, 0.03);
  const GraspPlan stiff = PlanGrasps(pen, grid, robot, Eigen::Vector2d(2.0, 1.0), params);
  EXPECT_TRUE(stiff.candidates.empty());
  EXPECT_FALSE(stiff.ungraspable);
  for (robots::ArmKind arm : {robots::ArmKind::k5Dof, robots::ArmKind::k7Dof}) {
    robots::ShellyParams turning = robot;
    turning.arm = arm;
    const GraspPlan plan = PlanGrasps(pen, grid, turning, Eigen::Vector2d(2.0, 1.0), params);
    ASSERT_FALSE(plan.candidates.empty()) << robots::ArmKindName(arm) << ": " << plan.reason;
    const GraspCandidate& best = plan.candidates.front();
    EXPECT_LT(best.site.width_m, 0.06);
    EXPECT_TRUE(grid.Free(grid.ToCell(best.base.position())));
    EXPECT_GT(std::abs(std::sin(best.base.yaw_rad)), 0.4);  // off the pen's axis
    const GraspWaypoints w = GraspArmWaypoints(best.site, best.base, turning, params);
    ASSERT_TRUE(w.ok);
    // At the grasp the gripper frame is the site's, or the same turned half a turn: the
    // fingers close across the pen.
    const Eigen::Isometry3d X_WG =
        best.base.ToIsometry() * robots::ArmForwardKinematics(turning, w.grasp);
    EXPECT_LT((X_WG.translation() - best.site.tip_W).norm(), 1e-6);
    EXPECT_NEAR(std::abs(X_WG.linear().col(1).dot(Eigen::Vector3d::UnitY())), 1.0, 1e-6);
    EXPECT_NEAR(X_WG.linear().col(0).dot(best.site.Approach()), 1.0, 1e-6);
    // No joint jumps along the way in.
    for (std::size_t k = 1; k < w.way_in.size(); ++k) {
      EXPECT_LE((w.way_in[k] - w.way_in[k - 1]).cwiseAbs().maxCoeff(),
                params.max_waypoint_step_rad);
    }
  }
}

TEST_F(GraspPlannerTest, TheSevenDofArmTakesTheMostManipulableElbowSwivel) {
  robots::ShellyParams seven = robot;
  seven.arm = robots::ArmKind::k7Dof;
  const GraspTarget cup = Object(2.0, 3.05, 0.07, 0.07, 0.1);
  const GraspPlan plan = PlanGrasps(cup, grid, seven, Eigen::Vector2d(2.0, 1.0), params);
  ASSERT_FALSE(plan.candidates.empty()) << plan.reason;
  const GraspCandidate& best = plan.candidates.front();
  const GraspWaypoints w = GraspArmWaypoints(best.site, best.base, seven, params);
  ASSERT_TRUE(w.ok);
  // Against every other swivel on the grid that reaches the same grasp.
  Eigen::Isometry3d X_BG = robots::ArmForwardKinematics(seven, w.grasp);
  const double chosen = robots::ArmManipulability(seven, w.grasp);
  int others = 0;
  for (int k = 0; k < params.elbow_angles; ++k) {
    const double theta = params.elbow_angle_max_rad * (2.0 * k / (params.elbow_angles - 1) - 1.0);
    if (const auto q = robots::ArmInverseKinematics(seven, X_BG, theta)) {
      ++others;
      EXPECT_LE(robots::ArmManipulability(seven, *q), chosen + 1e-12) << theta;
    }
  }
  EXPECT_GE(others, 2);
}

TEST_F(GraspPlannerTest, TooWideOrOutOfReachGivesNoCandidateAndSaysWhy) {
  const GraspPlan wide =
      PlanGrasps(Object(2.0, 3.05, 0.14, 0.12, 0.1), grid, robot, Eigen::Vector2d(2, 1), params);
  EXPECT_TRUE(wide.candidates.empty());
  EXPECT_TRUE(wide.ungraspable);
  EXPECT_NE(wide.reason.find("no grasp fits the object from any of 72 approaches"),
            std::string::npos)
      << wide.reason;
  // The magic grasp (the `grasp` privilege) takes any width.
  const GraspPlan magic = PlanGrasps(Object(2.0, 3.05, 0.14, 0.12, 0.1), grid, robot,
                                     Eigen::Vector2d(2, 1), params, /*any_width=*/true);
  EXPECT_FALSE(magic.candidates.empty()) << magic.reason;
  // The middle of a table whose far side is against a wall: beyond the arm's reach.
  map.tables[0].width_m = 1.4;
  map.tables[0].pose.y_m = 3.0;
  const OccupancyGrid deep(map, GridParams{});
  const GraspPlan far =
      PlanGrasps(Object(2.0, 3.0, 0.06, 0.06, 0.1), deep, robot, Eigen::Vector2d(2, 1), params);
  EXPECT_TRUE(far.candidates.empty());
  EXPECT_FALSE(far.ungraspable);
  EXPECT_NE(far.reason.find("out of the arm's reach"), std::string::npos) << far.reason;
}

TEST_F(GraspPlannerTest, ReadyPoseIsHighInFrontOfTheTorsoPointingDown) {
  const auto q = ArmReadyPose(robot);
  const Eigen::Isometry3d X = robots::ArmForwardKinematics(robot, q);
  EXPECT_NEAR(X.translation().x(), 0.26, 1e-9);
  EXPECT_NEAR(X.translation().z(), 1.22, 1e-9);
  EXPECT_LT(X.translation().head<2>().norm(), robot.base_radius_m);
  EXPECT_TRUE((X.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
}

}  // namespace
}  // namespace seekbench::planning
