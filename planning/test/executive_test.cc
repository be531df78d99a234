// The executive with fake behaviours: the order the plan runs in, replanning after a failure and
// after a sighting, an unreachable goal's reason, and a behaviour that throws.

#include "planning/executive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "planning/test/test_map.h"
#include "planning/updaters.h"

namespace seekbench::planning {
namespace {

// What the fakes do, and what they did.
struct Script {
  std::deque<int> answers;       // the tables the policy names, in turn
  int mug_table{1};              // where inspecting finds the mug
  std::vector<int> unreachable;  // tables whose drive fails
  bool navigate_forever{false};
  bool inspect_throws{false};
  int grasps_ok{100};            // grasps that hold; later ones fail
  std::vector<std::string> log;  // "behaviour(target)" per start, "abandon" per abandon
};

class Fake : public Behaviour {
 public:
  Fake(const char* name, ActionKind kind, std::string target, Script* script)
      : name_(name), kind_(kind), target_(std::move(target)), s_(script) {}
  const char* name() const override { return name_; }
  BehaviourResult Start(AgentContext& ctx, double) override {
    s_->log.push_back(std::string(name_) + "(" + target_ + ")");
    if (kind_ == ActionKind::kAskOracle) {
      const int table = s_->answers.front();
      s_->answers.pop_front();
      ctx.k.graph.SetEdge(EdgeKind::kBelievedAt, ctx.k.sought, ctx.k.table_nodes[table]);
      return BehaviourResult::Succeeded("asked");
    }
    if (kind_ == ActionKind::kExplore) return BehaviourResult::Failed("nothing to explore");
    return BehaviourResult::Running();
  }
  BehaviourResult Tick(AgentContext& ctx, const Observation&, double, Command* cmd) override {
    *cmd = ctx.Hold();
    if (++ticks_ < 3) return BehaviourResult::Running();
    Knowledge& k = ctx.k;
    const int table = k.TableOf(*k.graph.Find(target_.empty() ? "robot" : target_));
    switch (kind_) {
      case ActionKind::kGoToContainer:
        if (s_->navigate_forever) return BehaviourResult::Running();
        for (int u : s_->unreachable) {
          if (u == table) return BehaviourResult::Failed("no path: blocked");
        }
        return BehaviourResult::Succeeded("arrived");
      case ActionKind::kInspectContainer:
        if (s_->inspect_throws) throw std::runtime_error("boom");
        if (table == s_->mug_table) {
          k.found = GraspTarget{};
          k.found_node =
              k.graph.Observe("mug", Eigen::Vector3d::Zero(), 0.9, k.table_nodes[table], 0);
          k.graph.mutable_node(k.found_node).verified = true;
          return BehaviourResult::Succeeded("found");
        }
        k.graph.mutable_node(k.table_nodes[table]).searched = true;
        k.Drop(table);
        return BehaviourResult::Succeeded("miss");
      case ActionKind::kGrasp:
        if (s_->grasps_ok-- <= 0) return BehaviourResult::Failed("grasp_failed: nothing there");
        k.graph.RemoveEdgesFrom(EdgeKind::kOn, k.found_node);
        k.graph.SetEdge(EdgeKind::kHolds, k.robot, k.found_node);
        return BehaviourResult::Succeeded("grasped");
      case ActionKind::kHandOver:
        k.graph.RemoveEdgesFrom(EdgeKind::kHolds, k.robot);
        k.graph.SetEdge(EdgeKind::kHolds, k.person, k.found_node);
        return BehaviourResult::Succeeded("handed over");
      default:
        return BehaviourResult::Succeeded();
    }
  }
  void Abandon(AgentContext&) override { s_->log.push_back("abandon"); }

 private:
  const char* name_;
  ActionKind kind_;
  std::string target_;
  Script* s_;
  int ticks_{0};
};

// The executive's table with fakes: each records what it serves (its target's node name).
std::vector<BehaviourRow> FakeTable(Script* script) {
  std::vector<BehaviourRow> rows;
  for (const BehaviourRow& row : BehaviourTable()) {
    BehaviourRow fake = row;
    fake.make = [script,
                 row_name = row.behaviour](const BehaviourArgs& a) -> std::unique_ptr<Behaviour> {
      const char* name = row_name;
      // A drive serves the first action after it that is not a drive.
      const TaskAction* acting = &ActingAction(a.plan);
      ActionKind kind = a.plan.actions.front().kind;
      if (kind == ActionKind::kGoToRoom || kind == ActionKind::kGoToPerson) {
        kind = ActionKind::kGoToContainer;
      }
      if (kind == ActionKind::kGoToContainer && acting->kind == ActionKind::kGrasp) {
        kind = ActionKind::kGrasp;
        name = "grasp";
      }
      const std::string target =
          acting->target.valid() ? a.ctx.k.graph.node(acting->target).name : "";
      return std::make_unique<Fake>(name, kind, target, script);
    };
    rows.push_back(fake);
  }
  return rows;
}

struct Rig {
  explicit Rig(bool deliver) {
    params.deliver = deliver;
    UpdateRobotNode(k, Pose2{2.5, 1.0, 0}, 0);
    k.graph.SetEdge(EdgeKind::kIn, k.person, *k.graph.RoomOf(k.robot));
    k.request.label = "mug";
  }
  // Ticks until the query ends (or `max` ticks).
  void Run(int max = 400) {
    for (int i = 0; i < max && exec.state() == QueryState::kSearching; ++i) {
      Observation obs;
      obs.stamp_s = 0.05 * i;
      exec.Tick(obs, 0.05);
    }
  }
  int Count(EventType type, int table) const {
    int n = 0;
    for (const auto& e : events) n += e.type == type && e.table == table;
    return n;
  }

  Script script;
  AgentParams params;
  robots::ShellyParams robot;
  perception::Recognizer db = testing::MugRecognizer();
  Knowledge k{testing::TwoRoomMap(), robot, params};
  std::vector<AgentEvent> events;
  PathFollower follower{params.follower};
  AgentContext ctx{params, robot, db, k, events, follower, robots::BaseLaserInBase(robot)};
  Rng rng{0};
  Executive exec{&ctx, nullptr, &rng, FakeTable(&script)};
};

TEST(ExecutiveTest, RunsThePlanInOrderUntilDelivered) {
  Rig r(/*deliver=*/true);
  r.script.answers = {0, 1};
  r.exec.StartQuery();
  r.Run();
  EXPECT_EQ(r.exec.state(), QueryState::kDelivered);
  const std::vector<std::string> expected = {
      "ask_policy()",   "navigate(table_A)", "inspect(table_A)",
      "ask_policy()",   "navigate(table_B)", "inspect(table_B)",
      "grasp(table_B)", "navigate(person)",  "hand_over(person)"};
  EXPECT_EQ(r.script.log, expected);
}

TEST(ExecutiveTest, AFindQueryEndsWhenTheObjectIsVerified) {
  Rig r(/*deliver=*/false);
  r.script.answers = {1};
  r.exec.StartQuery();
  r.Run();
  EXPECT_EQ(r.exec.state(), QueryState::kFound);
  EXPECT_EQ(r.script.log.back(), "inspect(table_B)");
}

TEST(ExecutiveTest, AFailedDriveDropsTheTableAndAsksAgain) {
  Rig r(/*deliver=*/false);
  r.script.answers = {1, 0};
  r.script.unreachable = {1};
  r.script.mug_table = 0;
  r.exec.StartQuery();
  r.Run();
  EXPECT_EQ(r.exec.state(), QueryState::kFound);
  EXPECT_EQ(r.Count(EventType::kUnreachable, 1), 1);
  EXPECT_TRUE(r.k.graph.node(r.k.table_nodes[1]).unreachable);
  const std::vector<std::string> expected = {"ask_policy()", "navigate(table_B)", "ask_policy()",
                                             "navigate(table_A)", "inspect(table_A)"};
  EXPECT_EQ(r.script.log, expected);
}

Observation At(double stamp_s) {
  Observation o;
  o.stamp_s = stamp_s;
  return o;
}

TEST(ExecutiveTest, ASightingInPassingReplansTheDrive) {
  Rig r(/*deliver=*/false);
  r.script.answers = {0};
  r.script.navigate_forever = true;
  r.exec.StartQuery();
  for (int i = 0; i < 5; ++i) r.exec.Tick(At(0.05 * i), 0.05);
  ASSERT_EQ(r.script.log.back(), "navigate(table_A)");
  // An updater saw the mug on B: the belief moves and the knowledge's revision with it.
  r.k.graph.RemoveEdgesFrom(EdgeKind::kBelievedAt, r.k.sought);
  r.k.graph.SetEdge(EdgeKind::kBelievedAt, r.k.sought, r.k.table_nodes[1]);
  ++r.k.revision;
  r.exec.Tick(At(0.25), 0.05);
  const std::vector<std::string> expected = {"ask_policy()", "navigate(table_A)", "abandon",
                                             "navigate(table_B)"};
  EXPECT_EQ(r.script.log, expected);
  // A change the plan does not depend on leaves the drive running.
  ++r.k.revision;
  r.exec.Tick(At(0.3), 0.05);
  EXPECT_EQ(r.script.log.size(), expected.size());
}

TEST(ExecutiveTest, AnUnreachableGoalIsGivenUpWithItsReason) {
  Rig r(/*deliver=*/false);
  r.script.answers = {1, 0};
  r.script.mug_table = 1;
  // The only door between the rooms is closed: B, in the other room, is out of reach.
  r.k.graph.mutable_node(r.k.door_nodes[0]).blocked = true;
  r.exec.StartQuery();
  r.Run();
  EXPECT_EQ(r.exec.state(), QueryState::kNotFound);
  ASSERT_EQ(r.Count(EventType::kUnreachable, 1), 1);
  for (const auto& e : r.events) {
    if (e.type == EventType::kUnreachable) {
      EXPECT_EQ(e.detail, "no route through the rooms' doors reaches table_B");
    }
  }
  ASSERT_EQ(r.events.back().type, EventType::kGaveUp);
  EXPECT_EQ(r.events.back().detail, "all reachable tables inspected; unreachable: B");
}

TEST(ExecutiveTest, ABehaviourThatThrowsFailsTheQueryWithItsMessage) {
  Rig r(/*deliver=*/false);
  r.script.answers = {1, 1};
  r.script.inspect_throws = true;
  r.exec.StartQuery();
  r.Run();
  EXPECT_EQ(r.exec.state(), QueryState::kFailed);
  EXPECT_EQ(r.exec.failure_reason(), "behaviour_error: inspect: boom");
  EXPECT_EQ(r.events.back().type, EventType::kFailed);
  // The next query starts afresh.
  r.script.inspect_throws = false;
  r.exec.StartQuery();
  EXPECT_EQ(r.exec.state(), QueryState::kSearching);
  r.Run();
  EXPECT_EQ(r.exec.state(), QueryState::kFound);
}

// Ticks `r` until the query ends, the finger pads touching what is held for 0.05 s after each
// of the first `slips` grasps (then nothing: it slipped) and all the time after later ones; the
// arm stretched out ahead over table B's middle, or (`over_table` false) over the floor.
void RunSlipping(Rig& r, int slips, bool over_table = true) {
  r.params.hold_lost_s = 0.1;
  const std::vector<double> arm(robots::ArmJoints(r.robot.arm).size(), 0.0);
  const double reach =
      robots::ArmForwardKinematics(r.robot, robots::ArmQOf(arm)).translation().x();
  r.k.estimate = Pose2{(over_table ? 8.0 : 6.0) - reach, 0.8, 0.0};
  double held_since = -1;
  int grasps = 0;
  for (int i = 0; i < 600 && r.exec.state() == QueryState::kSearching; ++i) {
    Observation obs;
    obs.stamp_s = 0.05 * i;
    const bool holds = !r.k.graph.Targets(EdgeKind::kHolds, r.k.robot).empty();
    if (holds && held_since < 0) held_since = obs.stamp_s, ++grasps;
    if (!holds) held_since = -1;
    const bool touch = holds && (grasps > slips || obs.stamp_s - held_since < 0.06);
    obs.joints.finger_touch_n = {touch ? 20.0 : 0.0, touch ? 20.0 : 0.0};
    obs.joints.arm_rad = arm;
    WatchHold(r.k, r.params, r.robot, obs, obs.stamp_s);
    r.exec.Tick(obs, 0.05);
  }
}

int Occurrences(const std::vector<std::string>& log, const std::string& entry) {
  return static_cast<int>(std::count(log.begin(), log.end(), entry));
}

TEST(ExecutiveTest, AnObjectThatLeavesTheHandOverItsTableIsGraspedThereAgain) {
  Rig r(/*deliver=*/true);
  r.script.answers = {1};
  r.exec.StartQuery();
  RunSlipping(r, /*slips=*/1);
  EXPECT_EQ(r.exec.state(), QueryState::kDelivered) << r.exec.failure_reason();
  EXPECT_EQ(Occurrences(r.script.log, "grasp(table_B)"), 2);
  EXPECT_EQ(r.Count(EventType::kSlipped, 1), 1);
  EXPECT_EQ(r.k.regrasps, 1);
  EXPECT_EQ(r.script.log.back(), "hand_over(person)");
}

TEST(ExecutiveTest, AnObjectThatSlipsAgainAfterItsReGraspEndsTheQuerySlipped) {
  Rig r(/*deliver=*/true);
  r.script.answers = {1};
  r.exec.StartQuery();
  RunSlipping(r, /*slips=*/2);
  EXPECT_EQ(r.exec.state(), QueryState::kFailed);
  const std::string& why = r.exec.failure_reason();
  EXPECT_EQ(why.rfind("slipped: mug left the hand", 0), 0u) << why;
  EXPECT_NE(why.find("(after 1 re-grasp)"), std::string::npos) << why;
  EXPECT_EQ(Occurrences(r.script.log, "grasp(table_B)"), 2);
  EXPECT_TRUE(r.k.graph.Targets(EdgeKind::kHolds, r.k.robot).empty());
  EXPECT_EQ(r.script.log.back(), "abandon");  // the behaviour under way is stopped
}

TEST(ExecutiveTest, AReGraspThatFindsNothingEndsTheQuerySlippedWithBothReasons) {
  Rig r(/*deliver=*/true);
  r.script.answers = {1};
  r.script.grasps_ok = 1;
  r.exec.StartQuery();
  RunSlipping(r, /*slips=*/1);
  EXPECT_EQ(r.exec.state(), QueryState::kFailed);
  const std::string& why = r.exec.failure_reason();
  EXPECT_EQ(why.rfind("slipped: mug left the hand", 0), 0u) << why;
  EXPECT_NE(why.find("; grasped again: grasp_failed: nothing there"), std::string::npos) << why;
}

TEST(ExecutiveTest, AnObjectThatLeavesTheHandOverTheFloorEndsTheQuerySlipped) {
  Rig r(/*deliver=*/true);
  r.script.answers = {1};
  r.exec.StartQuery();
  RunSlipping(r, /*slips=*/1, /*over_table=*/false);
  EXPECT_EQ(r.exec.state(), QueryState::kFailed);
  const std::string& why = r.exec.failure_reason();
  EXPECT_EQ(why.rfind("slipped: mug left the hand", 0), 0u) << why;
  EXPECT_NE(why.find("no table under the hand"), std::string::npos) << why;
  EXPECT_EQ(Occurrences(r.script.log, "grasp(table_B)"), 1);
  EXPECT_EQ(r.Count(EventType::kSlipped, 1), 0);
}

TEST(ExecutiveTest, WithoutReGraspsASlipEndsTheQuery) {
  Rig r(/*deliver=*/true);
  r.params.max_regrasps = 0;
  r.script.answers = {1};
  r.exec.StartQuery();
  RunSlipping(r, /*slips=*/1);
  EXPECT_EQ(r.exec.state(), QueryState::kFailed);
  EXPECT_EQ(r.exec.failure_reason().rfind("slipped: mug left the hand", 0), 0u);
  EXPECT_EQ(Occurrences(r.script.log, "grasp(table_B)"), 1);
  EXPECT_EQ(r.Count(EventType::kSlipped, 1), 0);
}

TEST(ExecutiveTest, AHeldObjectIsNotLostWhileAPadTouchesIt) {
  Rig r(/*deliver=*/true);
  r.script.answers = {1};
  r.params.hold_lost_s = 0.1;
  r.exec.StartQuery();
  for (int i = 0; i < 400 && r.exec.state() == QueryState::kSearching; ++i) {
    Observation obs;
    obs.stamp_s = 0.05 * i;
    obs.joints.finger_touch_n = {0.0, 3.0};  // one pad on it: still in the hand
    WatchHold(r.k, r.params, r.robot, obs, obs.stamp_s);
    r.exec.Tick(obs, 0.05);
  }
  EXPECT_EQ(r.exec.state(), QueryState::kDelivered);
  EXPECT_TRUE(r.k.slipped.empty());
}

TEST(ExecutiveTest, ATableWithNoFreeApproachPoseIsOutOfReachForGood) {
  PriorMap map = testing::TwoRoomMap();
  // Table C boxed in by walls 0.2 m from its edges: the base stands nowhere near it.
  map.tables.push_back({"C", 0, Pose2{2.0, 1.0, 0.0}, 0.6, 0.4, 0.75});
  for (const auto& [a, b] : {std::pair{Eigen::Vector2d(1.5, 0.6), Eigen::Vector2d(2.5, 0.6)},
                             std::pair{Eigen::Vector2d(1.5, 1.4), Eigen::Vector2d(2.5, 1.4)},
                             std::pair{Eigen::Vector2d(1.5, 0.6), Eigen::Vector2d(1.5, 1.4)},
                             std::pair{Eigen::Vector2d(2.5, 0.6), Eigen::Vector2d(2.5, 1.4)}}) {
    map.walls.push_back({a, b, 0.1});
  }
  const AgentParams params;
  const robots::ShellyParams robot;
  Knowledge k(map, robot, params);  // no throw: the episode goes on
  ASSERT_EQ(k.views.size(), 3u);
  EXPECT_TRUE(k.views[2].empty());
  EXPECT_FALSE(k.views[0].empty());
  EXPECT_EQ(k.Candidates(), (std::vector<int>{0, 1}));
  EXPECT_EQ(k.Unreachable(), std::vector<std::string>{"C"});
  EXPECT_TRUE(std::isinf(k.table_distance[0][2]));
  EXPECT_THROW(k.ApproachPose(2), std::logic_error);
  // A new query makes the other tables reachable again, not this one.
  k.graph.mutable_node(k.table_nodes[0]).unreachable = true;
  k.ResetReach();
  EXPECT_FALSE(k.graph.node(k.table_nodes[0]).unreachable);
  EXPECT_TRUE(k.graph.node(k.table_nodes[2]).unreachable);
}

TEST(ExecutiveTest, EveryActionKindHasOneBehaviour) {
  for (ActionKind kind :
       {ActionKind::kAskOracle, ActionKind::kGoToRoom, ActionKind::kGoToContainer,
        ActionKind::kInspectContainer, ActionKind::kVerifyObject, ActionKind::kGrasp,
        ActionKind::kGoToPerson, ActionKind::kHandOver, ActionKind::kExplore}) {
    int rows = 0;
    for (const auto& row : BehaviourTable()) rows += row.action == kind;
    EXPECT_EQ(rows, 1) << ActionKindName(kind);
  }
}

}  // namespace
}  // namespace seekbench::planning
