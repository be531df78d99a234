// Grasps synthesized on an object's true surface (its visual mesh where the simulator put it),
// executed by the simulated arm: how often does the planner's grasp lift the object, and does it
// stay in the hand through the carry? This is the physics half of the grasp, without
// perception's errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "eval/episode/scene_to_map.h"
#include "planning/agent_params.h"
#include "planning/arm_collision.h"
#include "planning/arm_planner.h"
#include "planning/grasp_planner.h"
#include "scenes/catalog.h"
#include "scenes/object_geometry.h"
#include "sim/test/sim_fixture.h"

namespace seekbench::eval {
namespace {

// Points on the mesh's triangles every ~5 mm, in W at `pose`.
std::vector<Eigen::Vector3d> SurfaceSamples(const scenes::TriMesh& mesh,
                                            const sim::BodyPose& pose) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d a = mesh.vertices[f[0]].cast<double>(),
                          b = mesh.vertices[f[1]].cast<double>(),
                          c = mesh.vertices[f[2]].cast<double>();
    const int n =
        std::max(1, static_cast<int>(std::ceil(std::max((b - a).norm(), (c - a).norm()) / 0.005)));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3d p = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        out.push_back(pose.position_W + pose.orientation_W * p);
      }
    }
  }
  return out;
}

struct Runner {
  sim::World* w;
  robots::ArmQ at;
  double gripper;
  Pose2 station;
  // Moves the arm (and gripper) to q over `seconds`, the base held at `station`, then 0.3 s.
  void Move(const robots::ArmQ& q, double to_gripper, double seconds) {
    const int n = std::max(1, static_cast<int>(seconds / 0.05));
    for (int k = 1; k <= n + 6; ++k) {
      const double s = std::min(1.0, static_cast<double>(k) / n);
      Command cmd;
      cmd.arm_rad.resize(4);
      for (int i = 0; i < 4; ++i) cmd.arm_rad[i] = at[i] + s * (q[i] - at[i]);
      cmd.gripper_m = gripper + s * (to_gripper - gripper);
      const Pose2 p = w->BasePose();
      const Eigen::Vector2d e = station.position() - p.position();
      const double c = std::cos(p.yaw_rad), sn = std::sin(p.yaw_rad);
      cmd.vx_mps = std::clamp(2.0 * (c * e.x() + sn * e.y()), -0.05, 0.05);
      cmd.vy_mps = std::clamp(2.0 * (-sn * e.x() + c * e.y()), -0.05, 0.05);
      cmd.wz_radps = std::clamp(2.0 * WrapAngle(station.yaw_rad - p.yaw_rad), -0.1, 0.1);
      w->ApplyCommand(cmd);
      ASSERT_EQ(w->Step(25), sim::StepStatus::kOk);
    }
    at = q;
    gripper = to_gripper;
  }
};

TEST(GraspPhysicsTest, SynthesizedGraspsLiftObjectsOfTheThesisScene) {
  int tried = 0, lifted = 0, carried = 0;
  const planning::GraspParams params;
  for (std::uint64_t seed : {0, 1, 2}) {
    sim::testing::SceneFixture f(seed, 64, 48, 8);
    const planning::OccupancyGrid grid(PriorMapFromScene(f.spec), planning::GridParams{});
    for (std::size_t i = 0; i < f.spec.objects.size(); ++i) {
      const scenes::ObjectInstance& o = f.spec.objects[i];
      if (o.mass_kg > 1.0) continue;
      sim::testing::SceneFixture g(seed, 64, 48, 8);
      sim::World* w = g.world.get();
      w->SetSleepRadius(0.35);
      ASSERT_EQ(w->Settle(0.3), sim::StepStatus::kOk);
      const int body = w->BodyId("obj_" + std::to_string(i));
      const sim::BodyPose pose = w->Body(body);
      // The true surface: the visual mesh where the object rests.
      const scenes::ObjectGeometry geometry =
          scenes::BuildObjectGeometry(scenes::FindCategory(o.category), o);
      planning::GraspTarget target;
      target.completed_W = SurfaceSamples(geometry.visual, pose);
      const double table_z = f.spec.tables[o.table].height_m;
      target.centroid_W = pose.position_W;
      target.footprint_m = o.size_m.head<2>();
      target.yaw_rad = o.yaw_rad;
      target.height_m = o.size_m.z();
      target.top_z_m = table_z + o.size_m.z();
      const planning::GraspPlan plan =
          planning::PlanGrasps(target, grid, g.robot, f.spec.robot_start.position(), params);
      if (plan.candidates.empty()) continue;
      const planning::GraspCandidate& c = plan.candidates.front();
      const planning::GraspWaypoints wp =
          planning::GraspArmWaypoints(c.site, c.base, g.robot, params);
      ASSERT_TRUE(wp.ok);
      w->SetBasePose(c.base);
      ASSERT_EQ(w->Settle(0.3), sim::StepStatus::kOk);
      if ((w->BasePose().position() - c.base.position()).norm() > 0.01) continue;
      const Eigen::Vector3d start = w->Body(body).position_W;
      Runner r{w, robots::ArmFold(g.robot), 0.05, c.base};
      // Around the object's and the table's true boxes to the pre-grasp.
      planning::ArmObstacles obstacles;
      obstacles.boxes.push_back({Eigen::Translation3d(pose.position_W) * pose.orientation_W,
                                 0.5 * o.size_m + Eigen::Vector3d::Constant(0.01), "object"});
      const scenes::Table& t = f.spec.tables[o.table];
      obstacles.boxes.push_back({Eigen::Translation3d(t.pose.x_m, t.pose.y_m, table_z - 0.02) *
                                     Eigen::AngleAxisd(t.pose.yaw_rad, Eigen::Vector3d::UnitZ()),
                                 Eigen::Vector3d(0.5 * t.length_m, 0.5 * t.width_m, 0.02),
                                 "table"});
      planning::ArmCollisionChecker checker(g.robot, c.base, obstacles, 0.02);
      checker.SetGripper(g.robot.gripper_max_m);
      const planning::ArmPath path = planning::PlanArmPath(checker, planning::ArmAsidePose(g.robot),
                                                           wp.pregrasp, planning::ArmPlanParams{});
      if (!path.ok()) {
        std::printf("seed %d %-15s: no arm path (%s)\n", static_cast<int>(seed), o.category.c_str(),
                    path.contact.c_str());
        continue;
      }
      ++tried;
      r.Move(planning::ArmAsidePose(g.robot), g.robot.gripper_max_m, 1.5);
      for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
        r.Move(path.waypoints[k], g.robot.gripper_max_m, std::max(0.3, path.durations_s[k - 1]));
      }
      for (std::size_t k = 1; k < wp.way_in.size(); ++k) {
        r.Move(wp.way_in[k], g.robot.gripper_max_m, 1.5 / (wp.way_in.size() - 1));
      }
      const Eigen::Vector3d before = w->Body(body).position_W;
      const Eigen::Vector3d tip = w->GripperPositionW();
      r.Move(wp.grasp, 0.0, 1.0);
      for (std::size_t k = 1; k < wp.way_up.size(); ++k) {
        r.Move(wp.way_up[k], 0.0, 1.5 / (wp.way_up.size() - 1));
      }
      const Eigen::Vector3d end = w->Body(body).position_W;
      const bool up = end.z() - start.z() > 0.1;
      // Carried: to the ready pose in the time the planner gives a held object, then held there
      // 2 s.
      const robots::ArmQ carry = planning::ArmReadyPose(g.robot);
      r.Move(
          carry, 0.0,
          planning::TimeArmPath({wp.lift, carry}, g.robot, planning::ArmPlanParams{}.Holding())[0]);
      r.Move(carry, 0.0, 2.0);
      const bool held = up && w->Body(body).position_W.z() - start.z() > 0.1;
      // What the judge's stages and hand-over go by: the hand touches what it holds.
      if (held) {
        EXPECT_TRUE(w->HandTouches(body)) << o.category;
      }
      // What the agent goes by: both finger pads' touch sensors feel what the hand holds.
      const auto touch = w->ReadJoints().finger_touch_n;
      if (held) {
        EXPECT_GE(std::min(touch[0], touch[1]), planning::AgentParams{}.min_touch_n)
            << o.category << ": pads " << touch[0] << " and " << touch[1] << " N";
      }
      if (!up) {
        EXPECT_FALSE(w->HandTouches(body) && end.z() - start.z() > 0.05) << o.category;
      }
      carried += held;
      lifted += up;
      std::printf(
          "seed %d %-15s %.3fx%.3fx%.3f %.2f kg: pitch %.2f width %.3f | tip err %.3f | moved "
          "%.3f before closing | rose %.3f gripper %.4f | %s\n",
          static_cast<int>(seed), o.category.c_str(), o.size_m.x(), o.size_m.y(), o.size_m.z(),
          o.mass_kg, c.site.pitch_rad, c.site.width_m, (tip - c.site.tip_W).norm(),
          (before - start).norm(), end.z() - start.z(), w->ReadJoints().gripper_m,
          held ? "held"
          : up ? "dropped"
               : "-");
    }
  }
  std::printf("lifted %d of %d, carried and held %d\n", lifted, tried, carried);
  // Measured 2026-12-20: 20 of 25 lifted and all 20 held through the carry (two jam jars tip out
  // of 45-degree grasps, a ball and a teddy bear slip out of the closing fingers, a wine glass's
  // grasp is not reached); on scene seeds 100..102, 21 of 30 lifted and 21 held.
  // This guards against regressions.
  ASSERT_GT(tried, 8);
  EXPECT_GE(4 * lifted, 3 * tried);
  EXPECT_GE(10 * carried, 9 * lifted);
}

}  // namespace
}  // namespace seekbench::eval
