#include "sim/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "sim/test/sim_fixture.h"

namespace seekbench::sim {
namespace {

TEST(WorldTest, BadXmlThrowsWithMujocoMessage) {
  EXPECT_THROW(World("<mujoco><worldbody><geom type='nonsense'/></worldbody></mujoco>", {}),
               std::runtime_error);
}

TEST(WorldTest, ObjectsRestAndNoWarnings) {
  testing::SceneFixture f;
  const int body = f.world->BodyId("obj_0");
  ASSERT_GE(body, 0);
  const Eigen::Vector3d before = f.world->Body(body).position_W;
  ASSERT_EQ(f.world->Settle(1.0), StepStatus::kOk) << f.world->diverged_reason();
  const Eigen::Vector3d after = f.world->Body(body).position_W;
  EXPECT_LT((after - before).norm(), 0.01);
  for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(f.world->data()->warning[i].number, 0) << i;
}

TEST(WorldTest, BaseFollowsTwistInBaseFrame) {
  testing::SceneFixture f;
  f.world->SetBasePose(Pose2{2.5, 3.0, M_PI / 2});
  Command cmd;
  cmd.vx_mps = 0.3;  // forward = +y in W at yaw pi/2
  cmd.arm_rad = {0.0, 1.7, -3.0, 2.6};
  f.world->ApplyCommand(cmd);
  ASSERT_EQ(f.world->Step(500), StepStatus::kOk);  // 1 s
  const Pose2 p = f.world->BasePose();
  EXPECT_NEAR(p.x_m, 2.5, 0.01);
  EXPECT_NEAR(p.y_m, 3.0 + 0.3, 0.03);
}

TEST(WorldTest, RobotContactsNameWhatTheRobotTouches) {
  testing::SceneFixture f;
  EXPECT_TRUE(f.world->RobotContactNames().empty());  // at the start, only the floor
  // The base 0.2 m from the middle of wall 0 (its radius is 0.28 m): it touches the wall.
  const scenes::Wall& w = f.spec.walls[0];
  const Eigen::Vector2d mid = 0.5 * (w.a + w.b), along = (w.b - w.a).normalized();
  const Eigen::Vector2d p = mid + 0.2 * Eigen::Vector2d(-along.y(), along.x());
  f.world->SetBasePose(Pose2{p.x(), p.y(), 0.0});
  ASSERT_EQ(f.world->Step(2), StepStatus::kOk);
  const auto names = f.world->RobotContactNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "wall_0 (robot_base)"), names.end())
      << (names.empty() ? "none" : names.front());
  EXPECT_EQ(f.world->RobotContacts() > 0, !names.empty());
}

TEST(WorldTest, DivergenceIsReportedNotReset) {
  testing::SceneFixture f;
  ASSERT_EQ(f.world->Step(100), StepStatus::kOk);
  const double before = f.world->time_s();
  f.world->data()->qvel[0] = std::nan("");
  EXPECT_EQ(f.world->Step(5), StepStatus::kDiverged);
  EXPECT_NE(f.world->diverged_reason().find("sim_diverged"), std::string::npos);
  // MuJoCo's reset does not turn the clock back: the failed step's time is kept and named.
  EXPECT_NEAR(f.world->time_s(), before + f.world->timestep_s(), 1e-9);
  EXPECT_NE(f.world->diverged_reason().find("at t=" + std::to_string(f.world->time_s())),
            std::string::npos)
      << f.world->diverged_reason();
  EXPECT_EQ(f.world->Step(1), StepStatus::kDiverged);
}

TEST(WorldTest, SameInputsSameState) {
  testing::SceneFixture a, b;
  Command cmd;
  cmd.vx_mps = 0.2;
  cmd.wz_radps = 0.3;
  for (auto* w : {a.world.get(), b.world.get()}) {
    w->ApplyCommand(cmd);
    w->Step(300);
  }
  for (int i = 0; i < a.world->model()->nq; ++i) {
    EXPECT_EQ(a.world->data()->qpos[i], b.world->data()->qpos[i]);
  }
}

}  // namespace
}  // namespace seekbench::sim

namespace seekbench::sim {
namespace {

// The agent's kinematic model (robots/) and the simulated robot (MJCF) must agree.
TEST(WorldTest, KinematicModelMatchesTheSimulatedRobot) {
  testing::SceneFixture f;
  const Pose2 base{3.0, 2.0, 0.7};
  f.world->SetBasePose(base);
  Command cmd;
  cmd.head_pan_rad = 0.4;
  cmd.head_tilt_rad = 0.6;
  cmd.arm_rad = {0.3, 0.5, -0.9, 0.4};
  f.world->ApplyCommand(cmd);
  f.world->Step(1500);
  f.world->SetBasePose(base);  // remove any base creep; joints keep their angles
  const JointState j = f.world->ReadJoints();
  const mjModel* m = f.world->model();
  const mjData* d = f.world->data();
  // Head camera: MuJoCo's camera frame looks along -z with +y up; ours is the optical frame.
  const int cam = f.world->CameraId("head_rgbd");
  const Eigen::Isometry3d X_WC =
      base.ToIsometry() * robots::HeadCameraInBase(f.robot, j.head_pan_rad, j.head_tilt_rad);
  const Eigen::Vector3d p_mj(d->cam_xpos[3 * cam], d->cam_xpos[3 * cam + 1],
                             d->cam_xpos[3 * cam + 2]);
  EXPECT_TRUE(X_WC.translation().isApprox(p_mj, 1e-6));
  Eigen::Matrix3d R_mj;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_mj(r, c) = d->cam_xmat[9 * cam + 3 * r + c];
  EXPECT_TRUE((X_WC.linear() * Eigen::Vector3d::UnitZ()).isApprox(-R_mj.col(2), 1e-6));
  EXPECT_TRUE((X_WC.linear() * Eigen::Vector3d::UnitY()).isApprox(-R_mj.col(1), 1e-6));
  // Gripper site.
  const int site = mj_name2id(m, mjOBJ_SITE, robots::ShellyNames::kGripperSite);
  const robots::ArmQ q = robots::ArmQOf(j.arm_rad);
  const Eigen::Vector3d tip =
      base.ToIsometry() * robots::ArmForwardKinematics(f.robot, q).translation();
  const Eigen::Vector3d tip_mj(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                               d->site_xpos[3 * site + 2]);
  EXPECT_TRUE(tip.isApprox(tip_mj, 1e-6)) << tip.transpose() << " vs " << tip_mj.transpose();
  // The arm servos track their targets.
  EXPECT_NEAR(j.arm_rad[1], 0.5, 0.05);
}

TEST(WorldTest, EveryArmsKinematicModelMatchesItsMjcfAndItsServosTrack) {
  for (robots::ArmKind arm :
       {robots::ArmKind::k4Dof, robots::ArmKind::k5Dof, robots::ArmKind::k7Dof}) {
    robots::ShellyParams robot;
    robot.arm = arm;
    Rng rng(3);
    const scenes::SceneSpec spec =
        scenes::SingleObjectScene(scenes::Catalog().front(), 0.0, 0.0, &rng);
    World world(scenes::ToMjcf(spec, robot, scenes::MjcfOptions{}), robot);
    const Pose2 base{0.5, -0.3, 0.4};
    world.SetBasePose(base);
    ASSERT_EQ(world.ReadJoints().arm_rad.size(), robots::ArmJoints(arm).size());
    // Joint angles written straight into the state: the site's whole pose is the model's.
    const robots::ArmQ lo = robots::ArmMin(robot), hi = robots::ArmMax(robot);
    robots::ArmQ q(lo.size());
    for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = lo[i] + (0.3 + 0.05 * i) * (hi[i] - lo[i]);
    mjData* d = world.data();
    const mjModel* m = world.model();
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const char* name = robots::ArmJoints(arm)[i].name;
      d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, name)]] = q[i];
    }
    mj_forward(m, d);
    const int site = mj_name2id(m, mjOBJ_SITE, robots::ShellyNames::kGripperSite);
    const Eigen::Isometry3d X_WG = base.ToIsometry() * robots::ArmForwardKinematics(robot, q);
    const Eigen::Vector3d p_mj(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                               d->site_xpos[3 * site + 2]);
    Eigen::Matrix3d R_mj;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_mj(r, c) = d->site_xmat[9 * site + 3 * r + c];
    EXPECT_LT((X_WG.translation() - p_mj).norm(), 1e-6) << robots::ArmKindName(arm);
    EXPECT_LT((X_WG.linear() - R_mj).cwiseAbs().maxCoeff(), 1e-6) << robots::ArmKindName(arm);
    // The servos hold a commanded pose with the arm's own weight on them.
    Command cmd;
    cmd.arm_rad = robots::ArmFoldVector(robot);
    const robots::ArmQ ready =
        *robots::ArmInverseKinematics(robot, Eigen::Vector3d(0.45, -0.1, 0.9), M_PI / 2 - 0.3);
    cmd.arm_rad.assign(ready.data(), ready.data() + ready.size());
    world.ApplyCommand(cmd);
    ASSERT_EQ(world.Step(1500), StepStatus::kOk) << robots::ArmKindName(arm);
    const JointState j = world.ReadJoints();
    for (Eigen::Index i = 0; i < ready.size(); ++i) {
      EXPECT_NEAR(j.arm_rad[i], ready[i], 0.05) << robots::ArmKindName(arm) << " joint " << i;
    }
  }
}

}  // namespace
}  // namespace seekbench::sim
