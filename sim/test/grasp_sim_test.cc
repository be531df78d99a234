// The simulated arm and gripper can pick objects up: a top grasp planned with the robot's own
// inverse kinematics, executed by the position servos, lifts objects of the thesis scene.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/geometry2d.h"
#include "sim/test/sim_fixture.h"

namespace seekbench::sim {
namespace {

double DistanceToTable(const scenes::Table& t, const Eigen::Vector2d& p) {
  return DistanceToRect(t.pose, t.length_m, t.width_m, p);
}

// Drives the arm from its current joint angles to q over `seconds`, then holds for 0.3 s.
void MoveArm(World* w, robots::ArmQ* at, const robots::ArmQ& q, double gripper, double seconds) {
  static double g0 = 0.05;
  const int n = static_cast<int>(seconds / 0.05);
  for (int k = 1; k <= n + 6; ++k) {
    const double s = std::min(1.0, static_cast<double>(k) / n);
    Command cmd;
    cmd.arm_rad.resize(4);
    for (int i = 0; i < 4; ++i) cmd.arm_rad[i] = (*at)[i] + s * (q[i] - (*at)[i]);
    cmd.gripper_m = g0 + s * (gripper - g0);
    w->ApplyCommand(cmd);
    ASSERT_EQ(w->Step(25), StepStatus::kOk);
  }
  *at = q;
  g0 = gripper;
}

TEST(GraspSimTest, TopGraspLiftsMostObjectsThatFitTheGripper) {
  int tried = 0, lifted = 0;
  for (std::uint64_t seed : {0, 1, 2}) {
    testing::SceneFixture f(seed, 64, 48, 8);
    f.world->SetSleepRadius(0.35);
    for (std::size_t i = 0; i < f.spec.objects.size(); ++i) {
      const scenes::ObjectInstance& o = f.spec.objects[i];
      if (std::min(o.size_m.x(), o.size_m.y()) > 0.08 || o.mass_kg > 1.0) continue;
      const scenes::Table& t = f.spec.tables[o.table];
      // A base pose 0.5 m from the object, outside the table, facing it; the fingers close
      // across the approach, so approach along the object's long side.
      std::optional<Pose2> base;
      for (int k = 0; k < 8 && !base; ++k) {
        const double a = o.yaw_rad + (o.size_m.x() >= o.size_m.y() ? 0.0 : M_PI / 2) + k * M_PI / 4;
        const Eigen::Vector2d p =
            o.position_W.head<2>() - 0.5 * Eigen::Vector2d(std::cos(a), std::sin(a));
        if (k % 2 == 0 && DistanceToTable(t, p) > 0.31) base = Pose2{p.x(), p.y(), a};
      }
      if (!base) continue;
      testing::SceneFixture g(seed, 64, 48, 8);
      World* w = g.world.get();
      w->SetSleepRadius(0.35);
      w->SetBasePose(*base);
      ASSERT_EQ(w->Settle(0.5), StepStatus::kOk);
      if ((w->BasePose().position() - base->position()).norm() > 0.01)
        continue;  // touches furniture
      const int body = w->BodyId("obj_" + std::to_string(i));
      const Eigen::Vector3d start = w->Body(body).position_W;
      const Eigen::Vector3d top_B =
          base->ToIsometry().inverse() * (start + Eigen::Vector3d(0, 0, 0.5 * o.size_m.z()));
      const double depth = std::min(0.05, 0.6 * o.size_m.z());
      auto ik = [&](double above) {
        return robots::ArmInverseKinematics(g.robot, top_B + Eigen::Vector3d(0, 0, above - depth),
                                            M_PI / 2);
      };
      const auto pre = ik(0.12), grasp = ik(0.0), lift = ik(0.2);
      if (!pre || !grasp || !lift) continue;
      ++tried;
      robots::ArmQ at = robots::ArmFold(g.robot);
      MoveArm(w, &at, *robots::ArmInverseKinematics(g.robot, {0.3, 0.0, 1.2}, M_PI / 2), 0.05, 1.5);
      MoveArm(w, &at, *pre, 0.05, 1.5);
      MoveArm(w, &at, *grasp, 0.05, 1.5);
      MoveArm(w, &at, *grasp, 0.0, 1.0);
      MoveArm(w, &at, *lift, 0.0, 1.5);
      const Eigen::Vector3d end = w->Body(body).position_W;
      const bool up = end.z() - start.z() > 0.12;
      lifted += up;
      std::printf("seed %d %-14s %.3fx%.3fx%.3f %.2f kg mu %.2f: rose %.3f m, gripper %.4f\n",
                  static_cast<int>(seed), o.category.c_str(), o.size_m.x(), o.size_m.y(),
                  o.size_m.z(), o.mass_kg, o.friction, end.z() - start.z(),
                  w->ReadJoints().gripper_m);
    }
  }
  std::printf("lifted %d of %d\n", lifted, tried);
  // Measured: 7 of 13 (thin and flat objects slip out or the fingers press on the table; a
  // stiff arm pressing down pushes the base). This guards against regressions.
  ASSERT_GT(tried, 8);
  EXPECT_GE(2 * lifted, tried);
}

}  // namespace
}  // namespace seekbench::sim
