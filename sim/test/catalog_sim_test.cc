// Every catalog model compiles in MuJoCo, rests stably on a table and renders.

#include <gtest/gtest.h>

#include <cmath>

#include "robots/shelly.h"
#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace seekbench::sim {
namespace {

// One test per category, so ctest spreads the catalog over the cores.
class CatalogSimTest : public ::testing::TestWithParam<std::string> {};

TEST_P(CatalogSimTest, EveryModelCompilesRestsAndRenders) {
  const robots::ShellyParams robot;
  for (const scenes::CategoryModel* m : scenes::CategoriesInGroup(GetParam())) {
    const scenes::CategoryModel& model = *m;
    Rng rng = Rng(7).Child(model.name);
    const scenes::SceneSpec spec = scenes::SingleObjectScene(model, 0.0, 0.05, &rng);
    scenes::MjcfOptions opt;
    opt.offscreen_width = 160;
    opt.offscreen_height = 120;
    World world(scenes::ToMjcf(spec, robot, opt), robot);
    world.SetBasePose(spec.robot_start);
    const int body = world.BodyId("obj_0");
    const BodyPose placed = world.Body(body);
    ASSERT_EQ(world.Settle(1.0), StepStatus::kOk) << model.name << ": " << world.diverged_reason();
    const BodyPose rest = world.Body(body);
    EXPECT_LT((rest.position_W - placed.position_W).norm(), 0.01) << model.name << " slid or fell";
    EXPECT_LT(std::acos(std::min(1.0, (rest.orientation_W * Eigen::Vector3d::UnitZ()).z())), 0.2)
        << model.name << " tipped over";
    Renderer renderer(world.model(), GlBackend::kOsmesa, 160, 120);
    RenderedFrame frame;
    renderer.RenderOrbit(world.data(), rest.position_W,
                         0.12 + 2.2 * spec.objects[0].size_m.maxCoeff(), 30.0, -35.0,
                         RenderRequest{true, false, true}, &frame);
    const int vis = world.GeomId("obj_0_vis");
    int pixels = 0;
    for (int g : frame.segmentation) pixels += g == vis;
    EXPECT_GT(pixels, 150) << model.name << " is (nearly) invisible: " << pixels << " pixels";
  }
}

INSTANTIATE_TEST_SUITE_P(Categories, CatalogSimTest, ::testing::ValuesIn(scenes::CatalogGroups()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace seekbench::sim
