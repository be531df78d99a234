#include "sim/world.h"

#include <cmath>

#include <gtest/gtest.h>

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

TEST(WorldTest, DivergenceIsReportedNotReset) {
  testing::SceneFixture f;
  f.world->data()->qvel[0] = std::nan("");
  EXPECT_EQ(f.world->Step(5), StepStatus::kDiverged);
  EXPECT_NE(f.world->diverged_reason().find("sim_diverged"), std::string::npos);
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
