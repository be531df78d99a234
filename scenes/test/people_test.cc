#include "scenes/people.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"

namespace seekbench::scenes {
namespace {

constexpr double kRobotRadius = 0.28, kReach = 0.45;

SceneSpec WithPeople(long long seed, int count) {
  SceneParams params;
  params.generator = "thesis_apartment";
  Rng rng(static_cast<std::uint64_t>(seed));
  SceneSpec s = Generate(params, &rng);
  for (int k = 0; k < count; ++k) {
    const Pose2 pose = SamplePersonPose(s, k % 2 == 1, kRobotRadius, kReach, 0.4,
                                        s.robot_start.position(), 0.6, &rng);
    s.people.push_back({"person_" + std::to_string(k), pose, k % 2 == 1});
  }
  return s;
}

TEST(PeopleTest, StandOrSitInARoomClearOfEverythingWithRoomToHandOver) {
  for (long long seed = 0; seed < 10; ++seed) {
    const SceneSpec s = WithPeople(seed, 3);
    ASSERT_EQ(s.people.size(), 3u);
    for (std::size_t k = 0; k < s.people.size(); ++k) {
      const Person& p = s.people[k];
      const Eigen::Vector2d at = p.pose.position();
      const int room = RoomAt(s, at);
      ASSERT_GE(room, 0) << "seed " << seed;
      EXPECT_GT((at - s.robot_start.position()).norm(), 0.6 + PersonBody::kFootprintRadius);
      for (const auto& w : s.walls) {
        EXPECT_GT(DistanceToSegment(at, w.a, w.b), PersonBody::kFootprintRadius);
      }
      for (const auto& t : s.tables) {
        EXPECT_GT(DistanceToRect(t.pose, t.length_m, t.width_m, at), 1.4) << t.name;
      }
      for (const auto& d : s.doors) EXPECT_GT((at - d.center).norm(), 1.2) << d.name;
      for (std::size_t j = 0; j < k; ++j) {
        EXPECT_GT((s.people[j].pose.position() - at).norm(), 2 * PersonBody::kFootprintRadius);
      }
      // The robot stands facing the palms, in the same room, clear of the furniture.
      const Pose2 stand = HandOverPose(p, kReach);
      EXPECT_EQ(RoomAt(s, stand.position()), room);
      EXPECT_NEAR((stand.position() - PalmCentreW(p).head<2>()).norm(), kReach, 1e-9);
      EXPECT_NEAR(std::cos(stand.yaw_rad - p.pose.yaw_rad), -1.0, 1e-9);
      // And where its drive stops, 0.4 m farther out, before it drives in.
      for (const double reach : {kReach, kReach + 0.4}) {
        const Eigen::Vector2d at_robot = HandOverPose(p, reach).position();
        EXPECT_EQ(RoomAt(s, at_robot), room);
        for (const auto& f : s.furniture) {
          EXPECT_GT(DistanceToRect(f.pose, f.length_m, f.width_m, at_robot), kRobotRadius);
        }
        for (const auto& w : s.walls) {
          EXPECT_GT(DistanceToSegment(at_robot, w.a, w.b), kRobotRadius);
        }
      }
    }
  }
}

TEST(PeopleTest, ThePalmsAreAheadOfTheBodyAtWaistOrKneeHeight) {
  const Person standing{"a", Pose2{1.0, 2.0, M_PI / 2}, false};
  const Person seated{"b", Pose2{1.0, 2.0, 0.0}, true};
  const Eigen::Vector3d ps = PalmCentreW(standing), pz = PalmCentreW(seated);
  EXPECT_NEAR(ps.x(), 1.0, 1e-12);
  EXPECT_NEAR(ps.y(), 2.0 + PersonBody::kHandsForward, 1e-12);
  EXPECT_GT(ps.z(), pz.z());
  EXPECT_NEAR(pz.x(), 1.0 + PersonBody::kHandsForward, 1e-12);
  // Over the palms: inside the tray's outline, above its surface.
  EXPECT_TRUE(OverPalms(standing, ps + Eigen::Vector3d(0.05, 0.0, 0.06), 0.0, 0.0, 0.3));
  EXPECT_FALSE(OverPalms(standing, ps + Eigen::Vector3d(0.25, 0.0, 0.06), 0.0, 0.0, 0.3));
  EXPECT_FALSE(OverPalms(standing, ps + Eigen::Vector3d(0.0, 0.0, -0.1), 0.0, 0.0, 0.3));
  EXPECT_FALSE(OverPalms(standing, ps + Eigen::Vector3d(0.0, 0.0, 0.5), 0.0, 0.0, 0.3));
}

TEST(PeopleTest, PlacingIsDeterministicAndTheRobotStartAvoidsThem) {
  const SceneSpec a = WithPeople(3, 2), b = WithPeople(3, 2);
  for (std::size_t k = 0; k < a.people.size(); ++k) {
    EXPECT_EQ(a.people[k].pose.x_m, b.people[k].pose.x_m);
    EXPECT_EQ(a.people[k].pose.yaw_rad, b.people[k].pose.yaw_rad);
  }
  Rng rng(11);
  for (int i = 0; i < 50; ++i) {
    const Pose2 start = SampleRobotStart(a, 0.1, kRobotRadius, &rng);
    for (const auto& p : a.people) {
      EXPECT_GT((start.position() - p.pose.position()).norm(),
                0.1 + kRobotRadius + PersonBody::kFootprintRadius);
    }
  }
  // The model holds each person as a kinematic body.
  const std::string xml = ToMjcf(a, robots::ShellyParams{}, {}).xml;
  EXPECT_NE(xml.find("<body name=\"person_0\" mocap=\"true\""), std::string::npos);
  EXPECT_NE(xml.find("person_1_chair_seat"), std::string::npos);
  EXPECT_NE(xml.find("person_0_palms"), std::string::npos);
}

}  // namespace
}  // namespace seekbench::scenes
