// The contract every behaviour keeps, checked for each in a kinematic closed loop: it ends
// within its budget or fails with a reason; it never commands motion toward a laser return
// inside the safety distance; it is safe to abandon mid-way.

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>

#include "planning/arm_planner.h"
#include "planning/behaviours.h"
#include "planning/test/closed_loop.h"
#include "planning/updaters.h"

namespace seekbench::planning {
namespace {

// Knowledge, context and the updaters the agent runs before its behaviours, in a loop.
struct Rig {
  explicit Rig(PriorMap m, const Pose2& start, std::vector<Segment2> extra = {})
      : map(std::move(m)),
        k(map, robot, Params()),
        loop(
            [&] {
              auto s = LaserMapSegments(map);
              s.insert(s.end(), extra.begin(), extra.end());
              return s;
            }(),
            start) {}
  static AgentParams Params() {
    AgentParams p;
    p.localize = false;
    p.max_grasp_attempts = 1;
    return p;
  }
  // The updaters on the current observation.
  Observation Sense() {
    const Observation obs = loop.Observe();
    const Pose2 pose = localizer.Update(ctx, obs);
    UpdateRobotNode(k, pose, obs.stamp_s);
    if (!k.map.complete) k.grid.MarkKnown(pose.position(), robot.base_radius_m);
    SeeObstacles(ctx, obs, pose);
    return obs;
  }
  // Starts `b` after the updaters, as the executive does.
  BehaviourResult Start(Behaviour* b) {
    Sense();
    return b->Start(ctx, loop.time());
  }
  // The updaters, then the behaviour's tick.
  BehaviourResult Tick(Behaviour* b, Command* cmd) {
    const Observation obs = Sense();
    const BehaviourResult r = b->Tick(ctx, obs, loop.dt(), cmd);
    loop.Apply(*cmd);
    return r;
  }

  PriorMap map;
  AgentParams params = Params();
  robots::ShellyParams robot;
  perception::Recognizer db = testing::MugRecognizer();
  Knowledge k;
  std::vector<AgentEvent> events;
  PathFollower follower{params.follower};
  AgentContext ctx{params, robot, db, k, events, follower, robots::BaseLaserInBase(robot)};
  Localizer localizer;
  testing::KinematicLoop loop;
};

struct Case {
  std::string name;
  double budget_s;  // sim time within which it must end
  std::function<std::unique_ptr<Rig>()> rig;
  std::function<std::unique_ptr<Behaviour>(Rig&)> make;
};

// A mug found on table A of the two-room map, in the knowledge.
void FoundMug(Rig& r) {
  const MapTable& a = r.k.map.tables[0];
  GraspTarget g;
  g.centroid_W = Eigen::Vector3d(a.pose.x_m + 0.2, a.pose.y_m - 0.1, a.height_m + 0.05);
  g.footprint_m = Eigen::Vector2d(0.08, 0.08);
  g.top_z_m = a.height_m + 0.1;
  g.height_m = 0.1;
  r.k.found = g;
  r.k.request.label = "mug";
  r.k.found_node = r.k.graph.Observe("mug", g.centroid_W, 0.9, r.k.table_nodes[0], 0.0);
  r.k.graph.mutable_node(r.k.found_node).verified = true;
}

// The mug of FoundMug held in the hand, grasped 3 cm below its top.
void HoldMug(Rig& r) {
  FoundMug(r);
  r.k.graph.RemoveEdgesFrom(EdgeKind::kOn, r.k.found_node);
  r.k.graph.SetEdge(EdgeKind::kHolds, r.k.robot, r.k.found_node);
  r.k.carry_arm_rad = ArmReadyPose(r.robot);
  // The hand points down: its approach axis (G's x) down into the mug.
  r.k.held_box = HeldBox{Eigen::Isometry3d(Eigen::Translation3d(0.02, 0, 0)),
                         Eigen::Vector3d(0.04, 0.04, 0.05)};
}

// Someone whose palms are `ahead_m` in front of `robot` at height `z_m`, facing it.
Caller CallerAhead(const Pose2& robot, double ahead_m, double z_m) {
  const Eigen::Vector2d u(std::cos(robot.yaw_rad), std::sin(robot.yaw_rad));
  const Eigen::Vector2d p = robot.position() + ahead_m * u;
  return Caller{Eigen::Vector3d(p.x(), p.y(), z_m), robot.yaw_rad + M_PI};
}

// A wall segment just beside the start, inside the safety distance of the footprint's left.
Segment2 Beside(const Pose2& p, double gap_m) {
  const double r = robots::ShellyParams{}.base_radius_m + gap_m;
  const Eigen::Vector2d left(-std::sin(p.yaw_rad), std::cos(p.yaw_rad));
  const Eigen::Vector2d fwd(std::cos(p.yaw_rad), std::sin(p.yaw_rad));
  const Eigen::Vector2d c = p.position() + r * left;
  return {c - 0.3 * fwd, c + 0.3 * fwd};
}

std::vector<Case> Cases() {
  const Pose2 start{2.5, 1.2, 0.0};
  std::vector<Case> cases;
  cases.push_back({"navigate", 120.0,
                   [=] {
                     return std::make_unique<Rig>(testing::TwoRoomMap(), start,
                                                  std::vector{Beside(start, 0.03)});
                   },
                   [](Rig& r) {
                     return std::make_unique<Navigate>(
                         Navigate::Goal{r.k.ApproachPose(1), Navigate::Purpose::kView, 1});
                   }});
  cases.push_back(
      {"inspect", 40.0,
       [] {  // at table A's approach pose
         return std::make_unique<Rig>(testing::TwoRoomMap(), Pose2{2.0, 2.15, M_PI / 2});
       },
       [](Rig&) { return std::make_unique<Inspect>(0); }});
  cases.push_back({"grasp", 240.0,
                   [=] {
                     auto r = std::make_unique<Rig>(testing::TwoRoomMap(), start);
                     FoundMug(*r);
                     return r;
                   },
                   [](Rig&) { return std::make_unique<Grasp>(Rng(7)); }});
  cases.push_back({"hand_over", 20.0,
                   [=] {
                     auto r = std::make_unique<Rig>(testing::TwoRoomMap(), start);
                     HoldMug(*r);
                     return r;
                   },
                   [](Rig&) { return std::make_unique<HandOver>(); }});
  cases.push_back({"hand_over_to_caller", 20.0,
                   [=] {
                     auto r = std::make_unique<Rig>(testing::TwoRoomMap(), start);
                     HoldMug(*r);
                     r->k.caller = CallerAhead(start, 0.8, 0.85);
                     return r;
                   },
                   [](Rig&) { return std::make_unique<HandOver>(); }});
  cases.push_back({"explore", 120.0,
                   [=] {
                     PriorMap m = testing::TwoRoomMap();
                     m.tables.clear();
                     m.complete = false;
                     return std::make_unique<Rig>(m, start, std::vector{Beside(start, 0.03)});
                   },
                   [](Rig&) { return std::make_unique<Explore>(); }});
  cases.push_back({"ask_policy", 0.1,
                   [=] {
                     auto r = std::make_unique<Rig>(testing::TwoRoomMap(), start);
                     r->k.request.label = "mug";
                     return r;
                   },
                   [](Rig&) {
                     static auto policy = MakeSearchPolicy("tsp", nullptr);
                     static Rng rng(1);
                     return std::make_unique<AskPolicy>(policy.get(), &rng, nullptr);
                   }});
  return cases;
}

TEST(HandOverTest, LowersTheObjectOverTheCallersPalmsOpensBacksOffAndFolds) {
  for (const double z : {0.70, 0.95}) {
    const Pose2 start{2.5, 1.2, 0.3};
    Rig rig(testing::TwoRoomMap(), start);
    HoldMug(rig);
    // From where the drive to the person stops: the hand-over drives the rest.
    rig.k.caller =
        CallerAhead(start, rig.params.handover_reach_m + rig.params.handover_approach_m, z);
    HandOver b;
    BehaviourResult r = rig.Start(&b);
    Command cmd;
    std::optional<Eigen::Isometry3d> released;  // the gripper frame in W when it let go
    while (r.running() && rig.loop.time() < 40.0) {
      r = rig.Tick(&b, &cmd);
      const bool handed = !rig.events.empty() && rig.events.back().type == EventType::kHandOver;
      if (handed && !released) {
        const robots::ArmQ q = robots::ArmQOf(cmd.arm_rad);
        released = rig.k.estimate.ToIsometry() * robots::ArmForwardKinematics(rig.robot, q);
        EXPECT_NEAR(cmd.gripper_m, rig.robot.gripper_max_m, 1e-9);  // open
        EXPECT_TRUE(rig.k.graph.Targets(EdgeKind::kHolds, rig.k.robot).empty());
      }
    }
    ASSERT_EQ(r.status, BehaviourStatus::kSucceeded) << r.reason;
    ASSERT_TRUE(released);
    // The mug's box over the palms, its lowest corner handover_release_m above them.
    const Eigen::Vector3d palm = rig.k.caller->palm_W;
    const Eigen::Vector3d centre = *released * Eigen::Vector3d(0.02, 0, 0);
    double lowest = 1e9;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner(0.02 + (c & 1 ? 0.04 : -0.04), c & 2 ? 0.04 : -0.04,
                                   c & 4 ? 0.05 : -0.05);
      lowest = std::min(lowest, (*released * corner).z());
    }
    EXPECT_LT((centre.head<2>() - palm.head<2>()).norm(), 0.01) << "palms at " << z;
    EXPECT_NEAR(lowest - palm.z(), rig.params.handover_release_m, 0.01) << "palms at " << z;
    // Folded at the end, backed off first: the fold swings the forearm out over the palms.
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(cmd.arm_rad[i], robots::ArmFold(rig.robot)[i], 1e-9);
    EXPECT_NEAR((rig.k.estimate.position() - palm.head<2>()).norm(),
                rig.params.handover_reach_m + rig.params.handover_back_off_m, 0.04);
  }
}

TEST(HandOverTest, PalmsOutOfReachArePersonUnreachable) {
  // Palms held up at 1.9 m: the base drives in, and the arm cannot reach over them.
  const Pose2 start{2.5, 1.2, 0.0};
  Rig rig(testing::TwoRoomMap(), start);
  HoldMug(rig);
  rig.k.caller =
      CallerAhead(start, rig.params.handover_reach_m + rig.params.handover_approach_m, 1.9);
  HandOver b;
  BehaviourResult r = rig.Start(&b);
  Command cmd;
  while (r.running() && rig.loop.time() < 20.0) r = rig.Tick(&b, &cmd);
  EXPECT_EQ(r.status, BehaviourStatus::kFailed);
  EXPECT_NEAR((rig.k.estimate.position() - start.position()).norm(), rig.params.handover_approach_m,
              0.03);
  EXPECT_EQ(r.reason.rfind("person_unreachable:", 0), 0u) << r.reason;
}

class BehaviourContract : public ::testing::TestWithParam<Case> {};

TEST_P(BehaviourContract, EndsWithinItsBudgetOrFailsWithAReason) {
  const Case& c = GetParam();
  auto rig = c.rig();
  auto b = c.make(*rig);
  BehaviourResult r = rig->Start(b.get());
  Command cmd;
  while (r.running() && rig->loop.time() < c.budget_s) r = rig->Tick(b.get(), &cmd);
  ASSERT_FALSE(r.running()) << c.name << " still running after " << c.budget_s << " s";
  if (r.status == BehaviourStatus::kFailed) {
    EXPECT_FALSE(r.reason.empty()) << c.name;
  }
}

TEST_P(BehaviourContract, NeverDrivesTowardALaserReturnInsideTheSafetyDistance) {
  const Case& c = GetParam();
  auto rig = c.rig();
  auto b = c.make(*rig);
  BehaviourResult r = rig->Start(b.get());
  Command cmd;
  int checked = 0;
  while (r.running() && rig->loop.time() < c.budget_s) {
    r = rig->Tick(b.get(), &cmd);
    const Eigen::Vector2d v(cmd.vx_mps, cmd.vy_mps);
    for (const auto& q : rig->k.scan_B) {
      if (q.norm() - rig->robot.base_radius_m > rig->params.safety_distance_m) continue;
      ++checked;
      EXPECT_LE(v.dot(q.normalized()), 1e-9) << c.name << " at t=" << rig->loop.time();
    }
  }
  if (c.name == "navigate" || c.name == "explore") {
    EXPECT_GT(checked, 0) << "the wall beside the start was never inside the safety distance";
  }
}

TEST_P(BehaviourContract, IsSafeToAbandonMidWay) {
  const Case& c = GetParam();
  auto rig = c.rig();
  auto b = c.make(*rig);
  BehaviourResult r = rig->Start(b.get());
  Command cmd;
  while (r.running() && rig->loop.time() < 0.5 * c.budget_s && rig->loop.time() < 3.0) {
    r = rig->Tick(b.get(), &cmd);
  }
  b->Abandon(rig->ctx);
  b.reset();
  EXPECT_FALSE(rig->follower.active()) << c.name;
  EXPECT_FALSE(rig->k.glimpse_pending) << c.name;
  const Command hold = rig->ctx.Hold();
  EXPECT_EQ(hold.vx_mps, 0.0);
  EXPECT_EQ(hold.vy_mps, 0.0);
  EXPECT_EQ(hold.wz_radps, 0.0);
  // Another behaviour starts cleanly from there.
  if (rig->k.map.tables.empty()) return;
  Navigate next(Navigate::Goal{rig->k.ApproachPose(1), Navigate::Purpose::kView, 1});
  const BehaviourResult s = next.Start(rig->ctx, rig->loop.time());
  EXPECT_TRUE(s.running() || s.status == BehaviourStatus::kSucceeded) << c.name << ": " << s.reason;
}

INSTANTIATE_TEST_SUITE_P(EveryBehaviour, BehaviourContract, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace seekbench::planning
