#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "eval/offline/catalog_grasps.h"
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

}  // namespace
}  // namespace seekbench::eval
