#include <gtest/gtest.h>

#include <cmath>

#include "robots/shelly.h"

namespace seekbench::robots {
namespace {

TEST(ShellyKinematicsTest, CameraLooksForwardAtZeroPanTilt) {
  const ShellyParams p;
  const Eigen::Isometry3d X_BC = HeadCameraInBase(p, 0.0, 0.0);
  EXPECT_TRUE((X_BC.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE((X_BC.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(X_BC.translation().z(), p.head_pan_height_m + p.camera_up_m, 1e-12);
}

TEST(ShellyKinematicsTest, LookAtPutsTargetOnOpticalAxis) {
  const ShellyParams p;
  const Eigen::Vector3d target(1.2, -0.4, 0.75);
  const auto [pan, tilt] = HeadLookAt(p, target);
  const Eigen::Vector3d t_C = HeadCameraInBase(p, pan, tilt).inverse() * target;
  EXPECT_NEAR(t_C.x() / t_C.z(), 0.0, 1e-6);
  EXPECT_NEAR(t_C.y() / t_C.z(), 0.0, 1e-6);
  EXPECT_GT(t_C.z(), 0.0);
}

constexpr ArmKind kArms[] = {ArmKind::k4Dof, ArmKind::k5Dof, ArmKind::k7Dof};

ShellyParams WithArm(ArmKind arm) {
  ShellyParams p;
  p.arm = arm;
  return p;
}

// A seeded configuration well inside the joint limits.
ArmQ SomeConfiguration(const ShellyParams& p, int k) {
  const ArmQ lo = ArmMin(p), hi = ArmMax(p);
  ArmQ q(lo.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double u = 0.5 + 0.35 * std::sin(1.7 * k + 2.3 * i + 0.4 * k * i);
    q[i] = lo[i] + u * (hi[i] - lo[i]);
  }
  return q;
}

TEST(ShellyKinematicsTest, EveryArmHasItsJointsInChainOrder) {
  EXPECT_EQ(ArmDof(WithArm(ArmKind::k4Dof)), 4);
  EXPECT_EQ(ArmDof(WithArm(ArmKind::k5Dof)), 5);
  EXPECT_EQ(ArmDof(WithArm(ArmKind::k7Dof)), 7);
  EXPECT_STREQ(ArmJoints(ArmKind::k7Dof)[2].name, "upper_arm_roll");
  EXPECT_STREQ(ArmJoints(ArmKind::k5Dof)[4].name, "wrist_roll");
  EXPECT_STREQ(ArmKindName(ArmKind::k7Dof), "7dof");
  // The rolls fold at 0; the main joints as the 4-DOF's.
  const ArmQ fold = ArmFold(WithArm(ArmKind::k7Dof));
  EXPECT_EQ(fold, MakeArmQ({0.0, 1.7, 0.0, -3.0, 0.0, 2.6, 0.0}));
}

TEST(ShellyKinematicsTest, JacobianMatchesFiniteDifferencesForEveryArm) {
  for (ArmKind arm : kArms) {
    const ShellyParams p = WithArm(arm);
    const ArmQ q = SomeConfiguration(p, 1);
    const auto J = ArmJacobian(p, q);
    ASSERT_EQ(J.cols(), ArmDof(p));
    const double h = 1e-6;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      ArmQ qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d Xp = ArmForwardKinematics(p, qp), Xm = ArmForwardKinematics(p, qm);
      const Eigen::Vector3d dv = (Xp.translation() - Xm.translation()) / (2 * h);
      EXPECT_LT((dv - J.block<3, 1>(0, i)).norm(), 1e-6) << ArmKindName(arm) << " joint " << i;
      // The angular part: the rotation's derivative is [w] R.
      const Eigen::Matrix3d dR = (Xp.linear() - Xm.linear()) / (2 * h);
      const Eigen::Matrix3d W = dR * Xp.linear().transpose();
      const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
      EXPECT_LT((w - J.block<3, 1>(3, i)).norm(), 1e-5) << ArmKindName(arm) << " joint " << i;
    }
  }
}

TEST(ShellyKinematicsTest, FoldedArmStaysInsideFootprint) {
  for (ArmKind arm : kArms) {
    const ShellyParams p = WithArm(arm);
    const Eigen::Vector3d tip = ArmForwardKinematics(p, ArmFold(p)).translation();
    EXPECT_LT(std::hypot(tip.x(), tip.y()), p.base_radius_m);
    EXPECT_GT(ArmManipulability(p, SomeConfiguration(p, 2)), 0.0);
  }
}

TEST(ShellyKinematicsTest, InverseKinematicsReachesTargetsPointingDown) {
  for (ArmKind arm : kArms) {
    const ShellyParams p = WithArm(arm);
    for (const Eigen::Vector3d& target :
         {Eigen::Vector3d(0.5, 0.0, 0.85), Eigen::Vector3d(0.4, -0.25, 0.8),
          Eigen::Vector3d(0.3, 0.3, 1.1), Eigen::Vector3d(0.6, 0.1, 0.75)}) {
      const auto q = ArmInverseKinematics(p, target, M_PI / 2);
      ASSERT_TRUE(q) << ArmKindName(arm) << " " << target.transpose();
      const Eigen::Isometry3d X_BG = ArmForwardKinematics(p, *q);
      EXPECT_LT((X_BG.translation() - target).norm(), 1e-9) << target.transpose();
      // The hand points down; the fingers close across the shoulder's yaw direction.
      EXPECT_TRUE(
          (X_BG.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
      const Eigen::Vector3d closing = X_BG.linear() * Eigen::Vector3d::UnitY();
      const Eigen::Vector2d reach = (target - p.arm_mount_B).head<2>().normalized();
      EXPECT_NEAR(closing.head<2>().dot(reach), 0.0, 1e-9);
      EXPECT_NEAR(closing.z(), 0.0, 1e-9);
    }
  }
}

TEST(ShellyKinematicsTest, TheLongerArmsTakeTheFourDofSolutionWithTheirRollsAtZero) {
  // Pointing down in the arm's vertical plane, the 5- and 7-DOF arms (elbow swivel 0) are the
  // 4-DOF arm with rolls at 0, also reaching up and back over the shoulder (the carry pose).
  const ShellyParams four;
  for (ArmKind arm : {ArmKind::k5Dof, ArmKind::k7Dof}) {
    const ShellyParams p = WithArm(arm);
    for (const Eigen::Vector3d& target :
         {Eigen::Vector3d(0.26, 0.0, 1.22), Eigen::Vector3d(0.5, 0.0, 0.85),
          Eigen::Vector3d(0.4, -0.25, 0.8), Eigen::Vector3d(0.34, 0.0, 1.30)}) {
      const auto q4 = ArmInverseKinematics(four, target, M_PI / 2);
      const auto q = ArmInverseKinematics(p, target, M_PI / 2);
      ASSERT_TRUE(q4 && q) << ArmKindName(arm) << " " << target.transpose();
      const auto& joints = ArmJoints(arm);
      for (std::size_t i = 0; i < joints.size(); ++i) {
        EXPECT_NEAR((*q)[i], joints[i].main >= 0 ? (*q4)[joints[i].main] : 0.0, 1e-9)
            << ArmKindName(arm) << " " << joints[i].name << " at " << target.transpose();
      }
    }
  }
}

TEST(ShellyKinematicsTest, InverseKinematicsRefusesWhatIsOutOfReachOrBeyondALimit) {
  for (ArmKind arm : kArms) {
    const ShellyParams p = WithArm(arm);
    EXPECT_FALSE(ArmInverseKinematics(p, Eigen::Vector3d(1.2, 0.0, 0.8), M_PI / 2));
    EXPECT_FALSE(ArmInverseKinematics(p, Eigen::Vector3d(-0.4, 0.0, 0.9), M_PI / 2));  // yaw
    EXPECT_TRUE(ArmInverseKinematics(p, Eigen::Vector3d(0.6, 0.0, 0.95), 0.0));
  }
}

TEST(ShellyKinematicsTest, FullPoseInverseKinematicsInvertsForwardKinematics) {
  // Whatever pose an arm's forward kinematics gives, its inverse reaches again.
  for (ArmKind arm : {ArmKind::k4Dof, ArmKind::k5Dof}) {
    const ShellyParams p = WithArm(arm);
    int reached = 0;
    for (int k = 0; k < 40; ++k) {
      const ArmQ q = SomeConfiguration(p, k);
      const Eigen::Isometry3d X = ArmForwardKinematics(p, q);
      const auto back = ArmInverseKinematics(p, X);
      if (!back) continue;  // the elbow-down twin of an elbow-up pose is not solved for
      ++reached;
      EXPECT_TRUE(ArmForwardKinematics(p, *back).isApprox(X, 1e-6)) << ArmKindName(arm) << k;
    }
    EXPECT_GE(reached, 10) << ArmKindName(arm);
  }
}

TEST(ShellyKinematicsTest, TheSevenDofElbowSwivelsAboutTheShoulderWristLine) {
  const ShellyParams p = WithArm(ArmKind::k7Dof);
  // A side grasp approaching 40 degrees across the shoulder's heading, which neither shorter
  // arm can take.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.55, -0.1, 0.85);
  X.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  EXPECT_FALSE(ArmInverseKinematics(WithArm(ArmKind::k4Dof), X));
  EXPECT_FALSE(ArmInverseKinematics(WithArm(ArmKind::k5Dof), X));
  const Eigen::Vector3d wrist = X.translation() - p.hand_m * X.linear().col(0);
  const Eigen::Vector3d u = (wrist - p.arm_mount_B).normalized();
  std::vector<Eigen::Vector3d> elbows;
  for (double theta : {-0.8, -0.4, 0.0, 0.4, 0.8}) {
    const auto q = ArmInverseKinematics(p, X, theta);
    ASSERT_TRUE(q) << theta;
    EXPECT_TRUE(ArmForwardKinematics(p, *q).isApprox(X, 1e-6)) << theta;
    const Eigen::Vector3d elbow = ArmLinkFrames(p, *q)[1].translation();
    EXPECT_NEAR((elbow - p.arm_mount_B).norm(), p.upper_arm_m, 1e-9);
    EXPECT_NEAR((wrist - elbow).norm(), p.forearm_m, 1e-9);
    // theta = 0: the elbow above the line, in its vertical plane; positive: to its left.
    const Eigen::Vector3d off = (elbow - p.arm_mount_B) - (elbow - p.arm_mount_B).dot(u) * u;
    const double side = u.cross(Eigen::Vector3d::UnitZ()).normalized().dot(off);
    if (theta == 0.0) {
      EXPECT_NEAR(side, 0.0, 1e-9);
      EXPECT_GT(off.z(), 0.0);
    } else {
      EXPECT_EQ(side < 0, theta > 0) << theta;  // u x z points right
    }
    elbows.push_back(elbow);
  }
  EXPECT_GT((elbows.front() - elbows.back()).norm(), 0.1);
  // The redundancy changes the manipulability, which the grasp planner maximizes.
  EXPECT_NE(ArmManipulability(p, *ArmInverseKinematics(p, X, -0.8)),
            ArmManipulability(p, *ArmInverseKinematics(p, X, 0.8)));
}

TEST(ShellyKinematicsTest, AWristRollTurnsTheFingersOfATopGrasp) {
  // Straight down with the fingers closing along the shoulder's heading: only with a roll.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.5, 0.0, 0.85);
  X.linear() = (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  EXPECT_FALSE(ArmInverseKinematics(WithArm(ArmKind::k4Dof), X));
  const auto q5 = ArmInverseKinematics(WithArm(ArmKind::k5Dof), X);
  ASSERT_TRUE(q5);
  EXPECT_NEAR(std::abs((*q5)[4]), M_PI / 2, 1e-9);
  EXPECT_TRUE(ArmInverseKinematics(WithArm(ArmKind::k7Dof), X));
}

// Close below the head, the tilting laser's housing hides what lies straight ahead; off to the
// side or farther away the camera sees past it.
TEST(ShellyKinematicsTest, TheLaserHousingHidesTheTabletopJustAheadButNotBesideOrFarther) {
  const ShellyParams p;
  EXPECT_EQ(SightBlockedBy(p, Eigen::Vector3d(0.5, 0.0, 0.5), 0.0), "tilt_laser");
  EXPECT_EQ(SightBlockedBy(p, Eigen::Vector3d(0.5, 0.3, 0.5), 0.0), "");
  EXPECT_EQ(SightBlockedBy(p, Eigen::Vector3d(1.2, 0.0, 0.5), 0.0), "");
}

TEST(ShellyKinematicsTest, AShapeContainsWhatLiesWithinItsMargin) {
  const ShellyParams p;
  // The upper arm's capsule lies along its link's x from the shoulder.
  const RobotShape arm = ArmShapes(p, 0.0)[0].front();
  const double r = p.upper_arm_radius_m;
  EXPECT_TRUE(ShapeContains(arm, Eigen::Vector3d(0.5 * p.upper_arm_m, 0, r + 0.02), 0.03));
  EXPECT_FALSE(ShapeContains(arm, Eigen::Vector3d(0.5 * p.upper_arm_m, 0, r + 0.04), 0.03));
  EXPECT_TRUE(ShapeContains(arm, Eigen::Vector3d(p.upper_arm_m + r + 0.02, 0, 0), 0.03));  // its cap
  EXPECT_FALSE(ShapeContains(arm, Eigen::Vector3d(p.upper_arm_m + r + 0.04, 0, 0), 0.03));
  // The base's cylinder and the torso's box, in the base frame.
  const auto body = BodyShapes(p);
  const double top = p.base_clearance_m + p.base_height_m;
  EXPECT_TRUE(ShapeContains(body[0], Eigen::Vector3d(p.base_radius_m + 0.01, 0, 0.5 * top), 0.02));
  EXPECT_FALSE(ShapeContains(body[0], Eigen::Vector3d(p.base_radius_m + 0.03, 0, 0.5 * top), 0.02));
  EXPECT_FALSE(ShapeContains(body[0], Eigen::Vector3d(0, 0, top + 0.03), 0.02));
  EXPECT_TRUE(ShapeContains(body[1], Eigen::Vector3d(p.torso_forward_m, 0, 0.8 * p.torso_top_m), 0.0));
}

}  // namespace
}  // namespace seekbench::robots
