#include "planning/arm_planner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "perception/inspect.h"
#include "planning/grasp_planner.h"

namespace seekbench::planning {
namespace {

struct ArmPlannerTest : ::testing::Test {
  robots::ShellyParams robot;
  ArmPlanParams params;

  robots::ArmQ Reach(double x, double y, double z) const {
    const auto q = robots::ArmInverseKinematics(robot, Eigen::Vector3d(x, y, z), M_PI / 2);
    EXPECT_TRUE(q.has_value());
    return q.value_or(robots::ArmQ{});
  }
  static ArmObstacles::Box Box(double x, double y, double z, double hx, double hy, double hz,
                               const std::string& name) {
    ArmObstacles::Box b;
    b.X_W = Eigen::Translation3d(x, y, z);
    b.half = Eigen::Vector3d(hx, hy, hz);
    b.name = name;
    return b;
  }
  // A post between the two pre-grasps to the left and right in front of the robot.
  ArmObstacles Post() const {
    ArmObstacles o;
    o.boxes.push_back(Box(0.45, 0.0, 0.8, 0.04, 0.04, 0.2, "post"));
    return o;
  }
};

TEST_F(ArmPlannerTest, TheFoldedAndReadyArmAreFreeOfTheRobotsOwnBody) {
  const ArmCollisionChecker checker(robot, Pose2{}, ArmObstacles{});
  EXPECT_EQ(checker.Contact(robots::ArmFold(robot)), "");
  EXPECT_EQ(checker.Contact(ArmReadyPose(robot)), "");
  EXPECT_EQ(checker.Contact(ArmAsidePose(robot)), "");
  // The forearm folded back into the torso is not.
  EXPECT_NE(checker.Contact(robots::MakeArmQ({0.0, 1.0, 2.5, 0.0})).find("robot torso"),
            std::string::npos);
}

TEST_F(ArmPlannerTest, ABlockedStraightLineIsPlannedAroundAndEverySegmentIsFree) {
  const ArmCollisionChecker checker(robot, Pose2{}, Post());
  const auto left = Reach(0.45, 0.25, 0.85), right = Reach(0.45, -0.25, 0.85);
  ASSERT_TRUE(checker.Free(left));
  ASSERT_TRUE(checker.Free(right));
  ASSERT_FALSE(checker.SegmentFree(left, right, 0.01));
  const ArmPath path = PlanArmPath(checker, left, right, params);
  ASSERT_TRUE(path.ok()) << ArmPlanStatusName(path.status);
  EXPECT_FALSE(path.direct);
  ASSERT_GE(path.waypoints.size(), 3u);
  EXPECT_EQ(path.waypoints.front(), left);
  EXPECT_EQ(path.waypoints.back(), right);
  for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
    EXPECT_TRUE(checker.SegmentFree(path.waypoints[k - 1], path.waypoints[k], 0.005)) << k;
  }
  EXPECT_GT(path.checks, 0);
  // Same inputs, same path.
  const ArmPath again = PlanArmPath(checker, left, right, params);
  EXPECT_EQ(again.waypoints, path.waypoints);
}

TEST_F(ArmPlannerTest, BudgetsAreCountedInChecksSoThePathDoesNotDependOnTheLoad) {
  const ArmCollisionChecker checker(robot, Pose2{}, Post());
  const auto left = Reach(0.45, 0.25, 0.85), right = Reach(0.45, -0.25, 0.85);
  ArmPlanParams p = params;
  p.max_checks = 3000;
  p.simplify_checks = 300;
  const ArmPath path = PlanArmPath(checker, left, right, p);
  ASSERT_TRUE(path.ok());
  // The budgets bound the work: each may be overrun by the step that crosses it (the
  // simplifier makes at least one pass).
  EXPECT_LE(path.checks, 2 * (p.max_checks + p.simplify_checks));
  // The same work while another thread loads the machine: the same path.
  std::atomic<bool> stop{false};
  std::thread load([&stop] {
    volatile double x = 0;
    while (!stop) x = x + std::sqrt(x + 1.0);
  });
  const ArmPath loaded = PlanArmPath(checker, left, right, p);
  stop = true;
  load.join();
  EXPECT_EQ(loaded.waypoints, path.waypoints);
  EXPECT_EQ(loaded.checks, path.checks);
  // Too small a budget finds no way around the post.
  p.max_checks = 5;
  EXPECT_EQ(PlanArmPath(checker, left, right, p).status, ArmPlanStatus::kNoPath);
}

TEST_F(ArmPlannerTest, AFreeStraightLineIsThePath) {
  const ArmCollisionChecker checker(robot, Pose2{}, ArmObstacles{});
  const auto a = Reach(0.45, 0.25, 0.85), b = Reach(0.5, 0.1, 0.9);
  const ArmPath path = PlanArmPath(checker, a, b, params);
  ASSERT_TRUE(path.ok());
  EXPECT_TRUE(path.direct);
  EXPECT_EQ(path.waypoints.size(), 2u);
}

TEST_F(ArmPlannerTest, EveryNamedPlannerFindsAWayAroundThePost) {
  const ArmCollisionChecker checker(robot, Pose2{}, Post());
  const auto left = Reach(0.45, 0.25, 0.85), right = Reach(0.45, -0.25, 0.85);
  ArmPlanParams p = params;
  p.max_checks = 20000;
  for (const char* name : {"RRT", "BiTRRT", "KPIECE1", "PRM"}) {
    p.planner = name;
    const ArmPath path = PlanArmPath(checker, left, right, p);
    EXPECT_TRUE(path.ok()) << name;
  }
  p.planner = "NoSuchPlanner";
  EXPECT_THROW(PlanArmPath(checker, left, right, p), std::invalid_argument);
}

TEST_F(ArmPlannerTest, ABlockedGoalIsReportedWithTheCollidingPair) {
  ArmObstacles o;
  o.boxes.push_back(Box(0.45, 0.25, 0.8, 0.05, 0.05, 0.05, "box"));
  const ArmCollisionChecker checker(robot, Pose2{}, o);
  const ArmPath path = PlanArmPath(checker, ArmReadyPose(robot), Reach(0.45, 0.25, 0.85), params);
  EXPECT_EQ(path.status, ArmPlanStatus::kGoalInCollision);
  EXPECT_NE(path.contact.find("box"), std::string::npos) << path.contact;
}

TEST_F(ArmPlannerTest, ObstaclesAreCheckedInTheWorldAtTheBasePose) {
  // The post in the world, the robot turned and moved: the same post in its frame.
  const Pose2 base{1.0, 2.0, M_PI / 2};
  ArmObstacles o;
  o.boxes.push_back(Box(1.0, 2.45, 0.8, 0.04, 0.04, 0.2, "post"));
  const ArmCollisionChecker checker(robot, base, o);
  EXPECT_FALSE(checker.Free(Reach(0.45, 0.0, 0.85)));
  EXPECT_TRUE(checker.Free(Reach(0.45, 0.25, 0.85)));
}

TEST_F(ArmPlannerTest, DepthPointsBlockThroughTheOctree) {
  ArmObstacles o;
  for (double y = -0.1; y <= 0.1; y += 0.01) {
    for (double z = 0.7; z <= 1.0; z += 0.01) o.points_W.emplace_back(0.45, y, z);
  }
  const ArmCollisionChecker checker(robot, Pose2{}, o);
  EXPECT_GT(checker.octree_leaves(), 0);
  EXPECT_EQ(checker.Contact(Reach(0.45, 0.25, 0.85)), "");
  EXPECT_NE(checker.Contact(Reach(0.45, 0.0, 0.85)).find("depth"), std::string::npos);
}

TEST_F(ArmPlannerTest, TheArmAloneLeavesOutTheHandAndAMovedBaseMovesTheChecks) {
  // A box about the finger tips at a top grasp: the hand is in it, the forearm above is not.
  ArmObstacles o;
  o.boxes.push_back(Box(0.45, 0.0, 0.85, 0.04, 0.1, 0.04, "object"));
  ArmCollisionChecker checker(robot, Pose2{}, o);
  const auto grasp = Reach(0.45, 0.0, 0.85);
  EXPECT_NE(checker.Contact(grasp, false).find("object"), std::string::npos);
  checker.SetArmOnly(true);
  EXPECT_EQ(checker.Contact(grasp, false), "");
  // Lowered 15 cm the forearm reaches in too.
  EXPECT_NE(checker.Contact(Reach(0.45, 0.0, 0.70), false).find("forearm - object"),
            std::string::npos);
  checker.SetArmOnly(false);
  // The robot moved 1 m back: the box is out of reach of the same joint angles, as it is for a
  // checker built there.
  const Pose2 back{-1.0, 0.0, 0.0};
  checker.SetBase(back);
  const ArmCollisionChecker built(robot, back, o);
  EXPECT_TRUE(checker.Free(grasp, false));
  EXPECT_TRUE(built.Free(grasp, false));
  // The robot's own body moved with it: the folded arm rests free of it there too.
  EXPECT_TRUE(checker.Free(robots::ArmFold(robot), false));
  // Back where it stood, the box is in the hand's way again.
  checker.SetBase(Pose2{});
  EXPECT_FALSE(checker.Free(grasp, false));
}

TEST_F(ArmPlannerTest, AHeldObjectMustClearTheTableAndPaddingOnlyAppliesWhenAsked) {
  ArmObstacles o;
  o.prisms.push_back({{{0.3, -0.5}, {0.9, -0.5}, {0.9, 0.5}, {0.3, 0.5}}, 0.71, 0.75, "table"});
  ArmCollisionChecker checker(robot, Pose2{}, o);
  // Finger tips 8 mm above the top: free exactly, not with 1 cm of padding.
  const auto low = Reach(0.45, 0.0, 0.758);
  EXPECT_TRUE(checker.Free(low, /*padded=*/false));
  EXPECT_FALSE(checker.Free(low, /*padded=*/true));
  // A 10 cm tall object held 2 cm deep hangs into the table there.
  checker.AttachBox(Eigen::Isometry3d(Eigen::Translation3d(0.03, 0, 0)),
                    Eigen::Vector3d(0.05, 0.03, 0.03));
  EXPECT_NE(checker.Contact(low, false).find("held object - table"), std::string::npos);
  EXPECT_EQ(checker.Contact(Reach(0.45, 0.0, 0.9), false), "");
  checker.DetachBox();
  EXPECT_TRUE(checker.Free(low, false));
}

TEST_F(ArmPlannerTest, AHeldObjectClearsTheLaserHousingFartherOut) {
  // A 20 cm object held across the hand touches the tilting laser's housing at the ready pose;
  // the arm's own links pass it (the simulator never pairs the robot with itself).
  ArmCollisionChecker checker(robot, Pose2{}, ArmObstacles{}, 0.02);
  checker.AttachBox(Eigen::Isometry3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())),
                    Eigen::Vector3d(0.01, 0.1, 0.01));
  EXPECT_EQ(checker.Contact(ArmReadyPose(robot)), "held object - robot tilt_laser");
  EXPECT_EQ(checker.Contact(ArmReadyPose(robot, 0.34, 1.22)), "");
}

TEST_F(ArmPlannerTest, TheCameraSeeingItsOwnArmIsNoObstacle) {
  // Depth points on the arm held aside (as the head camera sees it over a table), on the
  // torso, and one 10 cm clear of everything: the arm's points put the arm in collision where
  // it stands; dropped, only the clear point is left and the arm is free.
  const Pose2 base{1.0, 2.0, 0.5};
  const robots::ArmQ aside = ArmAsidePose(robot);
  const auto links = robots::ArmLinkFrames(robot, aside);
  const Eigen::Isometry3d X_WB = base.ToIsometry();
  ArmObstacles o;
  o.octree_resolution_m = 0.01;
  for (double s : {0.2, 0.5, 0.8}) {
    o.points_W.push_back(X_WB * links[0] * Eigen::Vector3d(s * robot.upper_arm_m, 0, 0));
    o.points_W.push_back(X_WB * links[1] * Eigen::Vector3d(s * robot.forearm_m, 0, 0.01));
  }
  o.points_W.push_back(X_WB * Eigen::Vector3d(robot.torso_forward_m, 0, 0.8 * robot.torso_top_m));
  const Eigen::Vector3d clear_W = X_WB * Eigen::Vector3d(1.2, 0.0, 0.8);
  o.points_W.push_back(clear_W);
  EXPECT_NE(ArmCollisionChecker(robot, base, o, 0.0).Contact(aside, false), "");
  EXPECT_EQ(DropOwnPoints(&o, robot, base, aside, 0.0, 0.03), 7);
  ASSERT_EQ(o.points_W.size(), 1u);
  EXPECT_TRUE(o.points_W[0].isApprox(clear_W));
  EXPECT_EQ(ArmCollisionChecker(robot, base, o, 0.0).Contact(aside, false), "");
}

TEST_F(ArmPlannerTest, TimingKeepsEveryJointWithinItsLimits) {
  const std::vector<robots::ArmQ> w = {robots::MakeArmQ({0, 0, 0, 0}),
                                       robots::MakeArmQ({0.5, -0.2, 1.0, 0.1}),
                                       robots::MakeArmQ({0.5, -0.2, 1.0, 0.1001})};
  const auto d = TimeArmPath(w, robot, params);
  ASSERT_EQ(d.size(), 2u);
  for (std::size_t k = 0; k < d.size(); ++k) {
    ASSERT_GT(d[k], 0.0);
    for (int i = 0; i < 4; ++i) {
      const double delta = std::abs(w[k + 1][i] - w[k][i]);
      // A trapezoid's mean speed is below its peak, the peak at most the limit.
      EXPECT_LE(delta / d[k], robots::ArmMaxVelocity(robot)[i] + 1e-12);
      EXPECT_GE(d[k], 2.0 * std::sqrt(delta / robots::ArmMaxAccel(robot)[i]) - 1e-12);
    }
  }
  // The elbow's 1 rad at 1 rad/s and 2 rad/s^2 takes 1.5 s.
  EXPECT_NEAR(d[0], 1.5, 1e-9);
}

TEST_F(ArmPlannerTest, AViewsObstaclesAreTheTableTheNeighboursAndTheRestOfTheDepth) {
  perception::SegmentedView view;
  auto& seg = view.segmentation;
  seg.plane_found = true;
  seg.plane_height_m = 0.75;
  seg.hull_W = {{0.3, -0.5}, {0.9, -0.5}, {0.9, 0.5}, {0.3, 0.5}};
  perception::ObjectCandidate target, neighbour;
  target.centroid_W = {0.55, 0.0, 0.8};
  target.extent_m = {0.06, 0.06, 0.1};
  neighbour.centroid_W = {0.55, 0.2, 0.8};
  neighbour.extent_m = {0.08, 0.08, 0.1};
  seg.objects = {target, neighbour};
  auto& pts = view.cloud.points;
  pts.emplace_back(0.55f, 0.0f, 0.85f);   // the target's top
  pts.emplace_back(0.55f, 0.2f, 0.85f);   // the neighbour's
  pts.emplace_back(0.7f, -0.3f, 0.751f);  // the table's top
  pts.emplace_back(0.6f, -0.4f, 1.0f);    // something else
  pts.emplace_back(1.0f, 0.0f, 0.01f);    // the floor
  const ArmObstacles o = ObstaclesFromView(view, 0, ArmSceneParams{});
  ASSERT_EQ(o.prisms.size(), 1u);
  EXPECT_DOUBLE_EQ(o.prisms[0].top_z_m, 0.75);
  ASSERT_EQ(o.boxes.size(), 1u);
  EXPECT_EQ(o.boxes[0].name, "object 1");
  ASSERT_EQ(o.points_W.size(), 1u);
  EXPECT_NEAR(o.points_W[0].z(), 1.0, 1e-6);
}

}  // namespace
}  // namespace seekbench::planning
