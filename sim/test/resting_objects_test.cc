// Objects rest kinematically and are simulated by carriers near the robot (resting_objects.h).

#include <gtest/gtest.h>

#include "sim/test/sim_fixture.h"

namespace seekbench::sim {
namespace {

Eigen::Vector3d ObjectPosition(const World& w, int i) {
  return w.Body(w.BodyId("obj_" + std::to_string(i))).position_W;
}

int Near(const scenes::SceneSpec& spec, const Pose2& base, double r) {
  int n = 0;
  for (const auto& o : spec.objects) n += (o.position_W.head<2>() - base.position()).norm() < r;
  return n;
}

TEST(RestingObjectsTest, FarObjectsRestExactlyNearOnesAreSimulated) {
  testing::SceneFixture f(0, 160, 120, /*carriers=*/8);
  const Pose2 far{9.0, 3.0, 0.0};  // room 2, away from table A
  f.world->SetBasePose(far);
  f.world->SetSleepRadius(0.7);  // objects within 0.7 m of the base footprint or the arm
  ASSERT_EQ(f.world->Settle(0.5), StepStatus::kOk);
  const int near = Near(f.spec, far, f.robot.base_radius_m + 0.7);
  EXPECT_EQ(f.world->sleeping(), static_cast<int>(f.spec.objects.size()) - f.world->carried());
  EXPECT_LE(f.world->carried(), near + 1);
  const Eigen::Vector3d before = ObjectPosition(*f.world, 0);  // on table A
  ASSERT_EQ(f.world->Step(2000), StepStatus::kOk);
  EXPECT_EQ((ObjectPosition(*f.world, 0) - before).norm(), 0.0);  // resting is exact

  // The robot comes to table A: its objects are simulated, drop the 1 mm they were placed
  // above the top and rest there.
  const auto& t = f.spec.tables[0];
  f.world->SetBasePose(Pose2{t.pose.x_m, t.pose.y_m - 0.9, M_PI / 2});
  ASSERT_EQ(f.world->Step(20), StepStatus::kOk);
  EXPECT_GE(f.world->carried(), 1);
  ASSERT_EQ(f.world->Step(500), StepStatus::kOk);
  const Eigen::Vector3d settled = ObjectPosition(*f.world, 0);
  EXPECT_LT((settled - before).norm(), 0.005);
  EXPECT_LT(settled.z(), before.z());

  // It leaves: the objects, at rest, return to kinematic bodies where the carrier left them.
  f.world->SetBasePose(far);
  ASSERT_EQ(f.world->Step(100), StepStatus::kOk);
  EXPECT_LT(f.world->carried(), 2);
  const Eigen::Vector3d released = ObjectPosition(*f.world, 0);
  EXPECT_LT((released - settled).norm(), 1e-4);
  ASSERT_EQ(f.world->Step(500), StepStatus::kOk);
  EXPECT_EQ((ObjectPosition(*f.world, 0) - released).norm(), 0.0);
}

TEST(RestingObjectsTest, CarriedObjectsMoveAsFreeBodiesDo) {
  // Every object carried (radius 0, enough carriers) against every object a free body: the
  // same physics, so the same resting poses to a fraction of a millimetre.
  testing::SceneFixture carried(0, 160, 120, /*carriers=*/64);
  testing::SceneFixture free(0, 160, 120, -1);
  carried.world->SetSleepRadius(0.0);
  ASSERT_EQ(carried.world->Settle(1.0), StepStatus::kOk);
  ASSERT_EQ(free.world->Settle(1.0), StepStatus::kOk);
  EXPECT_EQ(carried.world->carried(), static_cast<int>(carried.spec.objects.size()));
  for (int i = 0; i < static_cast<int>(carried.spec.objects.size()); ++i) {
    EXPECT_LT((ObjectPosition(*carried.world, i) - ObjectPosition(*free.world, i)).norm(), 5e-4)
        << carried.spec.objects[i].name << " carried "
        << ObjectPosition(*carried.world, i).transpose() << " free "
        << ObjectPosition(*free.world, i).transpose() << " placed "
        << carried.spec.objects[i].position_W.transpose();
  }
}

TEST(RestingObjectsTest, MoreNearObjectsThanCarriersAreCounted) {
  testing::SceneFixture f(0, 160, 120, /*carriers=*/1);
  f.world->SetSleepRadius(0.0);  // everything is near
  ASSERT_EQ(f.world->Step(20), StepStatus::kOk);
  EXPECT_EQ(f.world->carried(), 1);
  EXPECT_EQ(f.world->uncarried(), static_cast<int>(f.spec.objects.size()) - 1);
}

TEST(RestingObjectsTest, SameInputsSameState) {
  auto run = [] {
    testing::SceneFixture f(2, 160, 120, /*carriers=*/4);
    const auto& t = f.spec.tables[3];
    f.world->SetBasePose(Pose2{t.pose.x_m, t.pose.y_m - 0.9, M_PI / 2});
    f.world->Step(800);
    std::vector<double> x;
    for (int i = 0; i < static_cast<int>(f.spec.objects.size()); ++i) {
      const Eigen::Vector3d p = ObjectPosition(*f.world, i);
      x.insert(x.end(), {p.x(), p.y(), p.z()});
    }
    return x;
  };
  EXPECT_EQ(run(), run());
}

// The magic grasp (World::AttachToGripper): the object keeps its place in the hand as the arm
// moves, collides with nothing and needs no carrier, and falls once let go; with carriers and
// with free bodies alike.
TEST(RestingObjectsTest, AnAttachedObjectFollowsTheGripperAndFallsWhenLetGo) {
  for (const int carriers : {8, -1}) {
    SCOPED_TRACE(carriers);
    testing::SceneFixture f(0, 160, 120, carriers);
    const auto& t = f.spec.tables[0];
    f.world->SetBasePose(Pose2{t.pose.x_m, t.pose.y_m - 0.9, M_PI / 2});
    ASSERT_EQ(f.world->Settle(0.5), StepStatus::kOk);
    f.world->AttachToGripper(0);
    EXPECT_EQ(f.world->attached_object(), 0);
    const Eigen::Vector3d start = ObjectPosition(*f.world, 0);
    const double offset = (start - f.world->GripperPositionW()).norm();
    Command lift;
    const auto up = robots::ArmInverseKinematics(f.robot, Eigen::Vector3d(0.5, 0.0, 1.1), M_PI / 2);
    ASSERT_TRUE(up.has_value());
    lift.arm_rad.assign(up->begin(), up->end());
    f.world->ApplyCommand(lift);
    ASSERT_EQ(f.world->Step(1500), StepStatus::kOk);
    const Eigen::Vector3d held = ObjectPosition(*f.world, 0);
    EXPECT_GT((held - start).norm(), 0.1);  // it went with the hand
    EXPECT_NEAR((held - f.world->GripperPositionW()).norm(), offset, 0.005);
    EXPECT_EQ(f.world->uncarried(), 0);

    f.world->DetachFromGripper();
    EXPECT_EQ(f.world->attached_object(), -1);
    ASSERT_EQ(f.world->Step(1500), StepStatus::kOk);
    EXPECT_LT(ObjectPosition(*f.world, 0).z(), held.z() - 0.1);  // let go, it fell
  }
}

}  // namespace
}  // namespace seekbench::sim
