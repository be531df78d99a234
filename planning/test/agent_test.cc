#include "planning/agent.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(AgentTest, QueryForAnUnknownLabelIsLoggedAndSearched) {
  Agent agent = MakeAgent();
  agent.StartQuery("unicorn", 0.0);
  EXPECT_EQ(agent.state(), QueryState::kSearching);
  ASSERT_FALSE(agent.events().empty());
  EXPECT_NE(agent.events().back().detail.find("not a label the robot knows"), std::string::npos);
  Observation obs;
  obs.odometry = Pose2{2.5, 1.0, 0.0};
  const Command cmd = agent.Step(obs);
  EXPECT_EQ(agent.events().back().type, "choose");
  EXPECT_GT(std::hypot(cmd.vx_mps, cmd.vy_mps), 0.0);
}

}  // namespace
}  // namespace seekbench::planning
