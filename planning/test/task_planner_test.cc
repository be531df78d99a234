// The world model and the task planner on hand-built worlds.

#include "planning/task_planner.h"

#include <gtest/gtest.h>

namespace seekbench::planning {
namespace {

// Three rooms in a row, A - B - C, a table in B and one in C, the person in A with the robot.
struct Flat {
  PriorMap map;
  WorldModel wm;
  NodeId person, table_b, table_c;

  Flat() {
    map.rooms = {{"A", "living_room", {0, 0, 4, 4}},
                 {"B", "hallway", {4, 0, 8, 4}},
                 {"C", "kitchen", {8, 0, 12, 4}}};
    map.doors = {{"door_ab", 0, 1, {4, 2}, 1.0}, {"door_bc", 1, 2, {8, 2}, 1.0}};
    map.tables = {{"B", 1, Pose2{6, 3, 0}, 1.2, 0.6, 0.75},
                  {"C", 2, Pose2{10, 3, 0}, 1.2, 0.6, 0.75}};
    wm = WorldModel::FromPriorMap(map, Pose2{1, 1, 0});
    person = wm.AddNode(NodeKind::kPerson, "person");
    wm.SetEdge(EdgeKind::kIn, person, *wm.Find("A"));
    table_b = *wm.Find("table_B");
    table_c = *wm.Find("table_C");
  }
  // The oracle's answer as the executive records it.
  void Believe(const std::string& label, NodeId table) {
    const std::string name = "sought_" + label;
    const NodeId o = wm.Find(name).value_or(NodeId{});
    const NodeId id = o.valid() ? o : wm.AddNode(NodeKind::kObject, name);
    wm.mutable_node(id).label = label;
    wm.RemoveEdgesFrom(EdgeKind::kBelievedAt, id);
    wm.SetEdge(EdgeKind::kBelievedAt, id, table);
  }
  std::vector<std::string> Plan(const std::string& label) {
    const TaskPlan p = PlanDelivery(wm, {label, person});
    EXPECT_EQ(p.status, TaskPlanStatus::kPlanned) << p.reason;
    std::vector<std::string> out;
    for (const auto& a : p.actions) out.push_back(ToString(a, wm));
    return out;
  }
};

TEST(WorldModelTest, BuiltFromThePriorMap) {
  Flat f;
  EXPECT_EQ(f.wm.Nodes(NodeKind::kRoom).size(), 3u);
  EXPECT_EQ(f.wm.Nodes(NodeKind::kDoor).size(), 2u);
  EXPECT_EQ(f.wm.Nodes(NodeKind::kContainer).size(), 2u);
  EXPECT_EQ(*f.wm.RoomOf(f.table_c), *f.wm.Find("C"));
  EXPECT_EQ(*f.wm.RoomOf(*f.wm.Find("robot")), *f.wm.Find("A"));
  const auto adjacent = f.wm.AdjacentRooms(*f.wm.Find("B"));
  EXPECT_EQ(adjacent.size(), 2u);
  EXPECT_THROW(f.wm.AddNode(NodeKind::kRoom, "A"), std::invalid_argument);
  EXPECT_THROW(f.wm.node(NodeId{99}), std::out_of_range);
}

TEST(WorldModelTest, ObserveCreatesThenUpdatesAndSerializes) {
  Flat f;
  const NodeId a = f.wm.Observe("mug", {6, 3, 0.8}, 0.7, f.table_b, 12.0);
  const NodeId b = f.wm.Observe("mug", {6.1, 3, 0.8}, 0.9, f.table_b, 15.0);
  EXPECT_EQ(a, b);
  EXPECT_DOUBLE_EQ(f.wm.node(a).confidence, 0.9);
  EXPECT_TRUE(f.wm.HasEdge(EdgeKind::kOn, a, f.table_b));
  EXPECT_TRUE(f.wm.HasEdge(EdgeKind::kSees, *f.wm.Find("robot"), a));
  const std::string json = f.wm.ToJson();
  EXPECT_EQ(json, f.wm.ToJson());
  EXPECT_NE(json.find("{\"kind\":\"on\",\"from\":\"mug@table_B\",\"to\":\"table_B\""),
            std::string::npos)
      << json;
  EXPECT_NE(f.wm.ToText().find("mug@table_B -on-> table_B"), std::string::npos);
}

TEST(TaskPlannerTest, UnknownObjectAsksTheOracleFirst) {
  Flat f;
  EXPECT_EQ(f.Plan("mug"), std::vector<std::string>{"ask_oracle()"});
}

TEST(TaskPlannerTest, BelievedObjectIsFetchedThroughTheDoorsAndHandedOver) {
  Flat f;
  f.Believe("mug", f.table_c);
  const std::vector<std::string> expected = {"go_to_room(B)",
                                             "go_to_room(C)",
                                             "go_to_container(table_C)",
                                             "inspect_container(table_C)",
                                             "verify_object(table_C)",
                                             "grasp(table_C)",
                                             "go_to_room(B)",
                                             "go_to_room(A)",
                                             "go_to_person(person)",
                                             "hand_over(person)"};
  EXPECT_EQ(f.Plan("mug"), expected);
}

TEST(TaskPlannerTest, AMissReplansWithTheOracleAndASightingOnTheWayDiverts) {
  Flat f;
  f.Believe("mug", f.table_c);
  // Inspected C without the mug: the executive marks it searched; the belief is refuted.
  f.wm.mutable_node(f.table_c).searched = true;
  EXPECT_EQ(f.Plan("mug"), std::vector<std::string>{"ask_oracle()"});
  f.Believe("mug", f.table_b);
  EXPECT_EQ(f.Plan("mug").at(1), "go_to_container(table_B)");
  // Seen on table B while driving past: no inspection needed, verify it there.
  f.wm.mutable_node(f.table_c).searched = false;
  f.Believe("mug", f.table_c);
  f.wm.Observe("mug", {6, 3, 0.8}, 0.8, f.table_b, 20.0);
  const auto plan = f.Plan("mug");
  EXPECT_EQ(plan.at(1), "go_to_container(table_B)");
  EXPECT_EQ(plan.at(2), "verify_object(table_B)");
}

TEST(TaskPlannerTest, HeldObjectGoesStraightToThePerson) {
  Flat f;
  const NodeId mug = f.wm.Observe("mug", {6, 3, 0.8}, 0.9, f.table_b, 1.0);
  f.wm.RemoveEdge(EdgeKind::kOn, mug, f.table_b);
  f.wm.SetEdge(EdgeKind::kHolds, *f.wm.Find("robot"), mug);
  EXPECT_EQ(f.Plan("mug"), (std::vector<std::string>{"go_to_person(person)", "hand_over(person)"}));
}

TEST(TaskPlannerTest, ABlockedDoorWithNoOtherRouteIsUnreachable) {
  Flat f;
  f.Believe("mug", f.table_c);
  const NodeId door = *f.wm.Find("door_bc");
  f.wm.RemoveEdge(EdgeKind::kConnects, door, *f.wm.Find("C"));
  f.wm.RemoveEdge(EdgeKind::kConnects, *f.wm.Find("C"), door);
  const TaskPlan p = PlanDelivery(f.wm, {"mug", f.person});
  EXPECT_EQ(p.status, TaskPlanStatus::kUnreachable);
  EXPECT_NE(p.reason.find("table_C"), std::string::npos) << p.reason;
  EXPECT_GT(p.expanded, 0);
}

TEST(TaskPlannerTest, MisuseThrows) {
  Flat f;
  EXPECT_THROW(PlanDelivery(f.wm, {"mug", f.table_b}), std::invalid_argument);
  WorldModel empty;
  EXPECT_THROW(PlanDelivery(empty, {"mug", NodeId{0}}), std::invalid_argument);
}

TEST(TaskPlannerTest, TheRobotStartsWhereItIsAtAndAFindEndsAtAVerifiedSighting) {
  Flat f;
  f.Believe("mug", f.table_b);
  const NodeId robot = *f.wm.Find("robot");
  f.wm.RemoveEdgesFrom(EdgeKind::kIn, robot);
  f.wm.SetEdge(EdgeKind::kIn, robot, *f.wm.Find("B"));
  f.wm.SetEdge(EdgeKind::kAt, robot, f.table_b);
  EXPECT_EQ(f.Plan("mug").front(), "inspect_container(table_B)");
  // Seen there, not yet accepted: verify; accepted: a find is done, a delivery grasps.
  const NodeId mug = f.wm.Observe("mug", Eigen::Vector3d(6, 3, 0.8), 0.3, f.table_b, 1.0);
  EXPECT_EQ(f.Plan("mug").front(), "verify_object(table_B)");
  f.wm.mutable_node(mug).verified = true;
  DeliveryGoal find{"mug", f.person};
  find.deliver = false;
  const TaskPlan done = PlanDelivery(f.wm, find);
  EXPECT_EQ(done.status, TaskPlanStatus::kPlanned);
  EXPECT_TRUE(done.actions.empty());
  EXPECT_EQ(f.Plan("mug").front(), "grasp(table_B)");
  // Handed over: the goal holds.
  f.wm.RemoveEdgesFrom(EdgeKind::kOn, mug);
  f.wm.SetEdge(EdgeKind::kHolds, f.person, mug);
  EXPECT_TRUE(f.Plan("mug").empty());
}

TEST(TaskPlannerTest, WithNoContainerLeftItExploresOrIsExhausted) {
  Flat f;
  for (NodeId t : {f.table_b, f.table_c}) f.wm.mutable_node(t).searched = true;
  const TaskPlan none = PlanDelivery(f.wm, {"mug", f.person});
  EXPECT_EQ(none.status, TaskPlanStatus::kExhausted);
  EXPECT_EQ(none.reason, "no container left to search");
  DeliveryGoal explore{"mug", f.person};
  explore.can_explore = true;
  const TaskPlan more = PlanDelivery(f.wm, explore);
  ASSERT_EQ(more.actions.size(), 1u);
  EXPECT_EQ(more.actions[0].kind, ActionKind::kExplore);
  // One left that is not out of reach: ask the policy about it.
  f.wm.mutable_node(f.table_c).searched = false;
  EXPECT_EQ(f.Plan("mug"), std::vector<std::string>{"ask_oracle()"});
  f.wm.mutable_node(f.table_c).unreachable = true;
  EXPECT_EQ(PlanDelivery(f.wm, {"mug", f.person}).status, TaskPlanStatus::kExhausted);
}

}  // namespace
}  // namespace seekbench::planning
