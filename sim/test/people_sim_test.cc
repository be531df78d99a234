// People's hands in physics (scenes/people.h): what is let go over the palms stays there, and
// a person moves between queries as a kinematic body.

#include <gtest/gtest.h>

#include "scenes/people.h"
#include "sim/test/sim_fixture.h"

namespace seekbench::sim {
namespace {

struct PeopleFixture {
  scenes::SceneSpec spec;
  robots::ShellyParams robot;
  std::unique_ptr<World> world;
  PeopleFixture() {
    Rng rng(4);
    spec = scenes::Generate(scenes::SceneParams{}, &rng);
    for (int k = 0; k < 2; ++k) {
      const bool seated = k == 1;
      spec.people.push_back({"person_" + std::to_string(k),
                             scenes::SamplePersonPose(spec, seated, robot.base_radius_m, 0.45, 0.4,
                                                      spec.robot_start.position(), 0.6, &rng),
                             seated});
    }
    scenes::MjcfOptions opt;
    opt.offscreen_width = opt.offscreen_height = 64;
    world = std::make_unique<World>(scenes::ToMjcf(spec, robot, opt), robot);
    world->SetBasePose(spec.robot_start);
  }
  // Puts free object i with its centre at p_W, at rest.
  void Put(int i, const Eigen::Vector3d& p_W) {
    const mjModel* m = world->model();
    const int body = world->BodyId("obj_" + std::to_string(i));
    const int j = m->body_jntadr[body];
    mjtNum* q = world->data()->qpos + m->jnt_qposadr[j];
    for (int k = 0; k < 3; ++k) q[k] = p_W[k];
    q[3] = 1, q[4] = q[5] = q[6] = 0;
    for (int k = 0; k < 6; ++k) world->data()->qvel[m->jnt_dofadr[j] + k] = 0;
    mj_forward(m, world->data());
  }
};

TEST(PeopleSimTest, WhatIsLetGoOverThePalmsRestsInThem) {
  PeopleFixture f;
  ASSERT_EQ(f.world->Settle(0.3), StepStatus::kOk);
  int tried = 0;
  for (int i = 0; i < 6; ++i) {
    const auto& o = f.spec.objects[i];
    if (o.size_m.head<2>().maxCoeff() > 0.3) continue;
    const scenes::Person& person = f.spec.people[i % 2];
    const Eigen::Vector3d palm = scenes::PalmCentreW(person);
    f.Put(i, palm + Eigen::Vector3d(0, 0, 0.5 * o.size_m.z() + 0.03));
    ASSERT_EQ(f.world->Settle(2.0), StepStatus::kOk);
    const Eigen::Vector3d at =
        f.world->Body(f.world->BodyId("obj_" + std::to_string(i))).position_W;
    EXPECT_TRUE(scenes::OverPalms(person, at, 0.03, 0.0, 0.35))
        << o.category << " at " << at.transpose() << ", palms at " << palm.transpose();
    EXPECT_GT(at.z(), palm.z()) << o.category;
    ++tried;
    f.Put(i, Eigen::Vector3d(-20.0 - i, -20.0, 0.5));  // out of the way of the next
  }
  EXPECT_GE(tried, 3);
}

TEST(PeopleSimTest, APersonMovesAsAKinematicBody) {
  PeopleFixture f;
  const Pose2 to{f.spec.people[0].pose.x_m + 0.3, f.spec.people[0].pose.y_m, 0.5};
  f.world->PlacePerson("person_0", to);
  const BodyPose p = f.world->Body(f.world->BodyId("person_0"));
  EXPECT_NEAR(p.position_W.x(), to.x_m, 1e-9);
  EXPECT_NEAR(p.position_W.y(), to.y_m, 1e-9);
  EXPECT_NEAR(2 * std::atan2(p.orientation_W.z(), p.orientation_W.w()), 0.5, 1e-9);
  ASSERT_EQ(f.world->Step(100), StepStatus::kOk);
  EXPECT_NEAR(f.world->Body(f.world->BodyId("person_0")).position_W.x(), to.x_m, 1e-9);
  EXPECT_THROW(f.world->PlacePerson("person_9", to), std::invalid_argument);
}

}  // namespace
}  // namespace seekbench::sim
