#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "eval/episode/episode.h"
#include "eval/episode/load.h"
#include "eval/episode/scene_to_map.h"
#include "eval/episode/true_grasps.h"
#include "eval/offline/catalog_grasps.h"
#include "eval/test/test_paths.h"
#include "scenarios/scenario.h"
#include "scenes/catalog.h"

namespace seekbench::eval {
namespace {

std::set<std::string> Ungrasped(const std::vector<ModelGrasps>& models) {
  std::set<std::string> out;
  for (const auto& m : models) {
    if (m.candidates == 0) out.insert(m.model);
  }
  return out;
}

std::set<std::string> NoneFits(const std::vector<ModelGrasps>& models) {
  std::set<std::string> out;
  for (const auto& m : models) {
    if (m.ungraspable) out.insert(m.model);
  }
  return out;
}

// The catalog's graspability, per arm: what no grasp fits is the gripper's and the same for every
// arm; the arms that turn their fingers stand where the 4-DOF cannot and grasp at least what it
// does.
TEST(GraspabilityTest, EveryArmGraspsTheCatalogAndTheLongerArmsAtLeastWhatTheShorterDo) {
  std::vector<std::set<std::string>> missed, none_fits;
  for (robots::ArmKind arm :
       {robots::ArmKind::k4Dof, robots::ArmKind::k5Dof, robots::ArmKind::k7Dof}) {
    robots::ShellyParams robot;
    robot.arm = arm;
    const auto models = CatalogGrasps(robot, planning::GraspParams{}, 7);
    ASSERT_EQ(models.size(), scenes::Catalog().size());
    missed.push_back(Ungrasped(models));
    none_fits.push_back(NoneFits(models));
    std::string list;
    for (const auto& m : models) {
      if (m.candidates == 0) list += " " + m.model + " (" + m.reason + ")";
    }
    std::cout << robots::ArmKindName(arm) << ": " << missed.back().size() << " of " << models.size()
              << " without a grasp:" << list << "\n";
    // Most of the catalog: all but the flat and wide (a plate, a laptop, a book lying flat).
    EXPECT_LE(none_fits.back().size(), 12u);
    EXPECT_GE(models.size() - missed.back().size(), models.size() / 2);
  }
  EXPECT_EQ(none_fits[0], none_fits[1]);
  EXPECT_EQ(none_fits[0], none_fits[2]);
  for (int k = 1; k < 3; ++k) {
    for (const auto& m : missed[k]) {
      EXPECT_TRUE(missed[k - 1].count(m)) << m << " grasped by the shorter arm only";
    }
    EXPECT_LT(missed[k].size(), missed[0].size());
  }
}

// queries.targets: graspable asks only for what the arm can take where it stands in its home;
// `any` (the default) also for what it cannot, as draws of the same seeds show.
TEST(GraspabilityTest, GraspableTargetsAreObjectsWithAGraspOnTheirTrueSurface) {
  const std::string path = std::string(testing::kSourceDir) + "/scenarios/thesis/ch8_deliver.yaml";
  const scenarios::Scenario any = LoadScenarioFile(path, {"queries.targets=any"});
  const scenarios::Scenario graspable = LoadScenarioFile(path, {"queries.targets=graspable"});
  const robots::ShellyParams robot;
  int any_without = 0, asked = 0;
  for (long long seed = 0; seed < 4; ++seed) {
    const scenes::SceneSpec spec = EpisodeScene(graspable, seed);
    const planning::OccupancyGrid grid(PriorMapFromScene(spec), graspable.agent.grid);
    auto grasps_of = [&](const QueryRecord& q) {
      return TrueSurfaceGrasps(spec, spec.objects[q.target_index], grid, robot,
                               graspable.agent.grasp)
          .candidates.size();
    };
    for (const QueryRecord& q : PlannedQueries(graspable, seed)) {
      ++asked;
      EXPECT_GT(grasps_of(q), 0u) << "seed " << seed << ": " << q.target_object;
    }
    for (const QueryRecord& q : PlannedQueries(any, seed)) any_without += grasps_of(q) == 0;
  }
  EXPECT_GE(asked, 16);  // 4 homes with 4 or more tables to ask at
  EXPECT_GT(any_without, 0);
}

}  // namespace
}  // namespace seekbench::eval
