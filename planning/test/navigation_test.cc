// The executive's navigation in closed loop on a kinematic base and a synthetic base laser
// (no simulator): replanning around a closed door the prior map shows open, and giving up
// with a recorded reason when no route is left.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "planning/agent.h"
#include "planning/test/closed_loop.h"
#include "planning/test/fakes.h"
#include "planning/test/test_map.h"

namespace seekbench::planning {
namespace {

// The two rooms of TwoRoomMap with two 1 m doors in the shared wall, at (5, 1) and (5, 3).
PriorMap TwoDoorMap() {
  PriorMap m = testing::TwoRoomMap();
  m.walls.resize(4);  // the outer walls; then the shared one with two openings
  for (const auto& [y0, y1] : {std::pair{0.0, 0.5}, {1.5, 2.5}, {3.5, 4.0}}) {
    m.walls.push_back({Eigen::Vector2d(5, y0), Eigen::Vector2d(5, y1), 0.1});
  }
  m.doors = {{"south", 0, 1, Eigen::Vector2d(5, 1), 1.0},
             {"north", 0, 1, Eigen::Vector2d(5, 3), 1.0}};
  return m;
}

struct Outcome {
  std::vector<AgentEvent> events;
  Pose2 pose;
  bool arrived_at_b{false};
  bool ended{false};  // the query ended (gave up) before arriving anywhere it could inspect
};

// Drives the agent from `start` until it arrives at a table (then inspection would need a
// camera), the query ends, or `max_s` of simulated time pass. `closed` are segments the
// laser sees that the prior map does not show.
Outcome Drive(const PriorMap& map, const std::vector<Segment2>& closed, const Pose2& start,
              int target, double max_s = 120.0) {
  const perception::Recognizer db = testing::MugRecognizer();
  const testing::FixedOracle oracle(target);
  AgentParams params;
  params.localize = false;  // odometry is perfect here
  Agent agent(map, robots::ShellyParams{}, db, MakeSearchPolicy("ground_truth", &oracle), params,
              Rng(3));
  std::vector<Segment2> segments = LaserMapSegments(map);
  segments.insert(segments.end(), closed.begin(), closed.end());
  testing::KinematicLoop loop(segments, start);
  agent.StartQuery("mug", 0.0);
  Outcome run;
  while (loop.time() < max_s) {
    loop.Apply(agent.Step(loop.Observe()));
    run.pose = loop.pose();
    if (agent.state() != QueryState::kSearching) {
      run.ended = true;
      break;
    }
    const auto& e = agent.events();
    if (!e.empty() && e.back().type == EventType::kArrived) {
      run.arrived_at_b = e.back().table == 1;
      break;
    }
  }
  run.events = agent.events();
  return run;
}

int Count(const Outcome& r, const std::string& type, const std::string& detail = "") {
  int n = 0;
  for (const auto& e : r.events) {
    n += EventTypeName(e.type) == type &&
         (detail.empty() || e.detail.find(detail) != std::string::npos);
  }
  return n;
}

Segment2 Across(double x, double y, double w) { return {{x, y - 0.5 * w}, {x, y + 0.5 * w}}; }

TEST(NavigationTest, OpenDoorsNeedNoReplanning) {
  const Outcome r = Drive(TwoDoorMap(), {}, Pose2{0.6, 1.0, 0.0}, 1);
  EXPECT_TRUE(r.arrived_at_b);
  EXPECT_EQ(Count(r, "replan"), 0);
  EXPECT_EQ(Count(r, "door_blocked"), 0);
}

TEST(NavigationTest, AClosedDoorIsSeenAndTheOtherRouteTaken) {
  // The shortest route to B is the south door; it is closed, which the robot sees only when
  // it comes within the laser's marking range (4 m).
  const Outcome r = Drive(TwoDoorMap(), {Across(5.0, 1.0, 1.0)}, Pose2{0.6, 1.0, 0.0}, 1);
  EXPECT_TRUE(r.arrived_at_b) << "ended at " << r.pose.x_m << ", " << r.pose.y_m;
  EXPECT_GE(Count(r, "replan"), 1);
  EXPECT_EQ(Count(r, "door_blocked", "south"), 1);
  EXPECT_EQ(Count(r, "door_blocked", "north"), 0);
}

TEST(NavigationTest, WithBothDoorsClosedTheTableIsGivenUpWithAReason) {
  const Outcome r =
      Drive(TwoDoorMap(), {Across(5.0, 1.0, 1.0), Across(5.0, 3.0, 1.0)}, Pose2{0.6, 1.0, 0.0}, 1);
  EXPECT_FALSE(r.arrived_at_b);
  ASSERT_GE(Count(r, "unreachable"), 1);
  EXPECT_EQ(Count(r, "door_blocked"), 2);
  // Once B is out of reach the oracle's fallback is A, in the robot's room.
  bool unreachable_b = false;
  for (const auto& e : r.events)
    unreachable_b = unreachable_b || (e.type == EventType::kUnreachable && e.table == 1);
  EXPECT_TRUE(unreachable_b);
  EXPECT_EQ(r.events.back().type, EventType::kArrived);
  EXPECT_EQ(r.events.back().table, 0);
}

}  // namespace
}  // namespace seekbench::planning
