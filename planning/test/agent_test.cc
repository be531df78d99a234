#include "planning/agent.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/table_views.h"
#include "planning/test/test_map.h"

namespace seekbench::planning {
namespace {

Agent MakeAgent() {
  const perception::Recognizer db = testing::MugRecognizer();
  return Agent(testing::TwoRoomMap(), robots::ShellyParams{}, db, MakeSearchPolicy("tsp", nullptr),
               AgentParams{}, Rng(0));
}

TEST(AgentTest, ViewsFaceTheTableFromFreeSides) {
  const Agent agent = MakeAgent();
  const PriorMap map = testing::TwoRoomMap();
  const OccupancyGrid grid(map, GridParams{});
  for (int i = 0; i < static_cast<int>(map.tables.size()); ++i) {
    const auto& views = agent.Views(i);
    ASSERT_FALSE(views.empty());
    EXPECT_EQ(views.front().x_m, agent.ApproachPose(i).x_m);
    for (const Pose2& v : views) {
      EXPECT_TRUE(grid.Free(grid.ToCell(v.position())));
      const Eigen::Vector2d to_table = map.tables[i].pose.position() - v.position();
      EXPECT_NEAR(WrapAngle(std::atan2(to_table.y(), to_table.x()) - v.yaw_rad), 0.0, 1e-9);
    }
    // The approach pose is 0.75 m from a long edge; the second view looks from elsewhere.
    const Eigen::Vector2d first = views[0].position() - map.tables[i].pose.position();
    EXPECT_NEAR(first.norm(), 0.5 * map.tables[i].width_m + 0.75, 1e-9);
    ASSERT_EQ(views.size(), 2u);
    EXPECT_LT(
        first.normalized().dot((views[1].position() - map.tables[i].pose.position()).normalized()),
        0.1);
  }
  // Table A stands 0.5 m from the wall at y = 4: it is seen from the south, then an end.
  EXPECT_LT(agent.ApproachPose(0).y_m, map.tables[0].pose.y_m);
  EXPECT_NEAR(agent.Views(0)[1].y_m, map.tables[0].pose.y_m, 1e-9);
}

TEST(AgentTest, ACloserLookComesFromTheFreeEdgeNearestTheCluster) {
  const PriorMap map = testing::TwoRoomMap();
  const OccupancyGrid grid(map, GridParams{});
  const MapTable& a = map.tables[0];  // 1.2 x 0.6 m at (2, 3.2), 0.5 m from the wall at y = 4
  // A cluster near the south edge: seen from 0.45 m south of it, facing it.
  const Eigen::Vector2d south(1.8, 2.95);
  const auto from_south = CloserView(grid, a, south, 0.45);
  ASSERT_TRUE(from_south.has_value());
  EXPECT_NEAR(from_south->x_m, 1.8, 1e-9);
  EXPECT_NEAR(from_south->y_m, a.pose.y_m - 0.5 * a.width_m - 0.45, 1e-9);
  EXPECT_NEAR(from_south->yaw_rad, M_PI / 2, 1e-9);
  // Near the north edge, whose side the wall leaves no room on: another edge, still free and
  // facing the cluster.
  const Eigen::Vector2d north(2.4, 3.45);
  const auto other = CloserView(grid, a, north, 0.45);
  ASSERT_TRUE(other.has_value());
  EXPECT_TRUE(grid.Comfortable(grid.ToCell(other->position())));
  EXPECT_LT(other->y_m, 3.5);
  const Eigen::Vector2d to = north - other->position();
  EXPECT_NEAR(WrapAngle(std::atan2(to.y(), to.x()) - other->yaw_rad), 0.0, 1e-9);
  // Closer than the robot fits: nowhere.
  EXPECT_FALSE(CloserView(grid, a, south, 0.05).has_value());
}

TEST(AgentTest, ACloserLookTurnsTheArmOutOfTheWay) {
  const PriorMap map = testing::TwoRoomMap();
  const OccupancyGrid grid(map, GridParams{});
  const Eigen::Vector2d south(1.8, 2.95);
  const auto pose = CloserView(grid, map.tables[0], south, 0.45, M_PI / 2);
  ASSERT_TRUE(pose.has_value());
  // Same spot as facing it, the cluster a quarter turn to the robot's left.
  EXPECT_NEAR(pose->x_m, 1.8, 1e-9);
  EXPECT_NEAR(pose->yaw_rad, 0.0, 1e-9);
  const Eigen::Vector2d to = south - pose->position();
  EXPECT_NEAR(WrapAngle(std::atan2(to.y(), to.x()) - pose->yaw_rad), M_PI / 2, 1e-9);
}

TEST(AgentTest, TheHeadPansAcrossATableOneFrameDoesNotHold) {
  const robots::ShellyParams robot;
  const CameraIntrinsics K = CameraIntrinsics::FromFovy(640, 480, robot.camera_fovy_rad);
  // The robot 0.75 m off a long edge, facing the table's centre at the origin.
  const auto from_south = [](const MapTable& t) {
    return Pose2{0.0, -(0.5 * t.width_m + 0.75), M_PI / 2}.ToIsometry();
  };
  const MapTable side_table{"S", 0, Pose2{0, 0, 0}, 0.6, 0.45, 0.6};
  const auto one = TableSweep(side_table, from_south(side_table), robot, K, 3, 16);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(one[0].isApprox(Eigen::Vector3d(0, 0, 0.6)));

  const MapTable counter{"C", 0, Pose2{0, 0, 0}, 2.4, 0.6, 0.9};
  const auto sweep = TableSweep(counter, from_south(counter), robot, K, 3, 16);
  ASSERT_GE(sweep.size(), 2u);
  // Evenly along the long axis, at the top's height, symmetric about the centre.
  for (const Eigen::Vector3d& aim : sweep) {
    EXPECT_NEAR(aim.y(), 0.0, 1e-12);
    EXPECT_NEAR(aim.z(), 0.9, 1e-12);
  }
  EXPECT_NEAR(sweep.front().x(), -sweep.back().x(), 1e-12);
  EXPECT_NEAR(sweep.back().x() - sweep.front().x(), 2.4 * (1.0 - 1.0 / sweep.size()), 1e-12);
  // Allowed one frame only, the centre (the ends out of view).
  const auto capped = TableSweep(counter, from_south(counter), robot, K, 1, 16);
  ASSERT_EQ(capped.size(), 1u);
  EXPECT_TRUE(capped[0].isApprox(Eigen::Vector3d(0, 0, 0.9)));
  // Each frame speaks for the stretch around its aim; the end frames for what overhangs.
  const Eigen::Vector3d left_end(-1.3, 0.1, 0.95), right_end(1.3, -0.1, 0.95);
  EXPECT_EQ(SweepFrameOf(counter, sweep, left_end), 0u);
  EXPECT_EQ(SweepFrameOf(counter, sweep, right_end), sweep.size() - 1);
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    EXPECT_EQ(SweepFrameOf(counter, sweep, sweep[i] + Eigen::Vector3d(0.05, 0.2, 0.1)), i);
  }
  // The same counter seen end-on: its width fits, one frame.
  const Eigen::Isometry3d from_end = Pose2{-(1.2 + 0.75), 0.0, 0.0}.ToIsometry();
  EXPECT_EQ(TableSweep(counter, from_end, robot, K, 3, 16).size(), 1u);
}

TEST(AgentTest, QueryForAnUnknownLabelIsLoggedAndSearched) {
  Agent agent = MakeAgent();
  agent.StartQuery("unicorn", 0.0);
  EXPECT_EQ(agent.state(), QueryState::kSearching);
  ASSERT_FALSE(agent.events().empty());
  EXPECT_NE(agent.events().back().detail.find("not a label the robot knows"), std::string::npos);
  Observation obs;
  obs.odometry = Pose2{2.5, 1.0, 0.0};
  const Command cmd = agent.Step(obs);
  EXPECT_EQ(agent.events().back().type, EventType::kChoose);
  EXPECT_GT(std::hypot(cmd.vx_mps, cmd.vy_mps), 0.0);
}

// The informed policies fall back, and say why, where the semantic memory cannot rank.
TEST(AgentTest, RequestsThePlsaCannotRankFallBackWithTheReasonLogged) {
  auto words = std::make_shared<const perception::WordVectors>(
      perception::WordVectors::Open(SEEKBENCH_TEST_WORD_VECTORS));
  const perception::Recognizer db = testing::MugRecognizer();
  struct Case {
    std::string request;
    std::string reason;
  };
  for (const Case& c :
       {Case{"bring me the zxqv", "tsp (no known word in 'bring me the zxqv')"},
        Case{"", "tsp (empty request)"},
        Case{"bring me the mug", "tsp (no table left with labels in the semantic memory)"}}) {
    Agent agent(testing::TwoRoomMap(), robots::ShellyParams{}, db,
                MakeSearchPolicy("plsa", nullptr), AgentParams{}, Rng(0));
    agent.SetWordVectors(words);
    agent.StartQuery(c.request, 0.0);
    Observation obs;
    obs.odometry = Pose2{2.5, 1.0, 0.0};
    agent.Step(obs);
    std::string fallback;
    for (const auto& e : agent.events()) {
      if (e.type == EventType::kFallback) fallback = e.detail;
    }
    EXPECT_EQ(fallback, c.reason) << "request '" << c.request << "'";
    EXPECT_EQ(agent.state(), QueryState::kSearching);
  }
}

TEST(AgentTest, ARequestInWordsIsResolvedToTheLabelItNames) {
  const perception::Recognizer db = testing::MugRecognizer();
  Agent agent = MakeAgent();
  agent.StartQuery("could you bring me the mug, please", 0.0);
  EXPECT_EQ(agent.sought_label(), "mug");
  agent.SetWordVectors(std::make_shared<const perception::WordVectors>(
      perception::WordVectors::Open(SEEKBENCH_TEST_WORD_VECTORS)));
  agent.StartQuery("a coffee mug", 0.0);
  EXPECT_EQ(agent.sought_label(), "mug");  // the label most similar to the request
  EXPECT_NE(agent.events().back().detail.find("most similar label"), std::string::npos)
      << agent.events().back().detail;
}

}  // namespace
}  // namespace seekbench::planning
