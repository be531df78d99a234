#include "sim/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/sensors.h"
#include "sim/test/sim_fixture.h"

namespace seekbench::sim {
namespace {

class RendererBackendTest : public ::testing::TestWithParam<GlBackend> {};

TEST_P(RendererBackendTest, HeadDepthMatchesGeometry) {
  // Robot 1.5 m in front of a wall, camera level: the centre pixel's depth is the distance
  // from the optical centre to the wall.
  testing::SceneFixture f(0, 160, 120);
  f.world->SetBasePose(Pose2{2.5, 2.0, M_PI});  // facing -x, wall at x = 0.05 (inner face)
  Renderer r(f.world->model(), GetParam(), 160, 120);
  RenderedFrame out;
  r.Render(f.world->data(), f.world->CameraId("head_rgbd"), RenderRequest{true, true, true}, &out);
  ASSERT_EQ(out.depth.width, 160);
  const double cam_x = 2.5 - f.robot.camera_forward_m;
  const double expected = cam_x - 0.05;
  EXPECT_NEAR(out.depth.at(80, 30), expected, 0.02);
  // The wall geom fills the upper centre of the image.
  const int geom = out.segmentation[30 * 160 + 80];
  ASSERT_GE(geom, 0);
  EXPECT_EQ(std::string(mj_id2name(f.world->model(), mjOBJ_GEOM, geom)).rfind("wall_", 0), 0u);
  // The image is not blank.
  int lit = 0;
  for (auto c : out.rgb.data) lit += c > 20;
  EXPECT_GT(lit, 1000);
}

TEST_P(RendererBackendTest, TableObjectsAppearInSegmentation) {
  testing::SceneFixture f(0, 160, 120);
  const auto& t = f.spec.tables[0];
  f.world->SetBasePose(Pose2{t.pose.x_m, t.pose.y_m - 1.3, M_PI / 2});
  Command cmd;
  const auto [pan, tilt] = robots::HeadLookAt(f.robot, Eigen::Vector3d(1.3, 0, t.height_m));
  cmd.head_pan_rad = pan;
  cmd.head_tilt_rad = tilt;
  cmd.arm_rad = {0.0, 1.7, -3.0, 2.6};
  f.world->ApplyCommand(cmd);
  f.world->Step(1000);
  Renderer r(f.world->model(), GetParam(), 160, 120);
  RenderedFrame out;
  r.Render(f.world->data(), f.world->CameraId("head_rgbd"), RenderRequest{false, false, true},
           &out);
  int object_pixels = 0;
  for (int g : out.segmentation) {
    if (g >= 0 && std::string(mj_id2name(f.world->model(), mjOBJ_GEOM, g)).rfind("obj_", 0) == 0) {
      ++object_pixels;
    }
  }
  EXPECT_GT(object_pixels, 50);
}

INSTANTIATE_TEST_SUITE_P(Backends, RendererBackendTest,
                         ::testing::Values(GlBackend::kOsmesa, GlBackend::kEgl),
                         [](const auto& info) { return std::string(GlBackendName(info.param)); });

TEST(RendererTest, OversizedRequestThrows) {
  testing::SceneFixture f(0, 160, 120);
  EXPECT_THROW(Renderer(f.world->model(), GlBackend::kOsmesa, 640, 480), std::runtime_error);
}

}  // namespace
}  // namespace seekbench::sim
