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

TEST(ShellyKinematicsTest, JacobianMatchesFiniteDifferences) {
  const ShellyParams p;
  const std::array<double, 4> q{0.3, 0.4, -0.7, 0.2};
  const auto J = ArmJacobian(p, q);
  const double h = 1e-6;
  for (int i = 0; i < 4; ++i) {
    auto qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Vector3d dv =
        (ArmForwardKinematics(p, qp).translation() - ArmForwardKinematics(p, qm).translation()) /
        (2 * h);
    EXPECT_TRUE(dv.isApprox(J.block<3, 1>(0, i), 1e-5)) << "joint " << i;
  }
}

TEST(ShellyKinematicsTest, FoldedArmStaysInsideFootprint) {
  const ShellyParams p;
  const Eigen::Vector3d tip = ArmForwardKinematics(p, p.arm_fold_rad).translation();
  EXPECT_LT(std::hypot(tip.x(), tip.y()), p.base_radius_m);
  EXPECT_GT(ArmManipulability(p, {0.0, 0.3, -0.6, 0.3}), 0.0);
}

TEST(ShellyKinematicsTest, InverseKinematicsReachesTargetsPointingDown) {
  const ShellyParams p;
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0.5, 0.0, 0.85), Eigen::Vector3d(0.4, -0.25, 0.8),
        Eigen::Vector3d(0.3, 0.3, 1.1), Eigen::Vector3d(0.6, 0.1, 0.75)}) {
    const auto q = ArmInverseKinematics(p, target, M_PI / 2);
    ASSERT_TRUE(q) << target.transpose();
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

TEST(ShellyKinematicsTest, InverseKinematicsRefusesWhatIsOutOfReachOrBeyondALimit) {
  const ShellyParams p;
  EXPECT_FALSE(ArmInverseKinematics(p, Eigen::Vector3d(1.2, 0.0, 0.8), M_PI / 2));
  EXPECT_FALSE(ArmInverseKinematics(p, Eigen::Vector3d(-0.4, 0.0, 0.9), M_PI / 2));  // yaw limit
  EXPECT_TRUE(ArmInverseKinematics(p, Eigen::Vector3d(0.6, 0.0, 0.95), 0.0));
}

}  // namespace
}  // namespace seekbench::robots
