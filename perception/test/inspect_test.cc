#include "perception/inspect.h"

#include <gtest/gtest.h>

#include <limits>

namespace seekbench::perception {
namespace {

Recognizer TinyRecognizer() {
  std::vector<LabelledView> views;
  const int app = AppearanceLength(FeatureParams{});
  for (int l = 0; l < 2; ++l) {
    for (int i = 0; i < 3; ++i) {
      ObjectFeatures f;
      f.vfh.assign(kVfhBins, 0.001f * (i + 1) + 0.01f * l);
      f.extent_m = Eigen::Vector3d(0.08 + 0.1 * l + 0.002 * i, 0.08, 0.1);
      f.appearance.assign(app, 0.1f * l + 0.01f * i);
      views.push_back({l == 0 ? "mug" : "book", f});
    }
  }
  return Recognizer::Train(views, {}, {5, 4, 1}, "inspect test");
}

// A 320 x 240 frame whose every pixel has depth `z` (camera optical frame = world here).
RgbdFrame Frame(float z) {
  RgbdFrame f;
  f.intrinsics = CameraIntrinsics::FromFovy(320, 240, 0.8);
  f.depth.width = 320;
  f.depth.height = 240;
  f.depth.depth_m.assign(320 * 240, z);
  f.rgb.width = 320;
  f.rgb.height = 240;
  f.rgb.data.assign(320 * 240 * 3, 128);
  return f;
}

// The camera 1.3 m up looking along +x (optical z), level.
Eigen::Isometry3d Camera() {
  Eigen::Matrix3d R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = Eigen::Vector3d(0, 0, 1.3);
  return X;
}

TEST(InspectTest, AWallAllNanDepthOrATableBehindGiveEmptyResults) {
  const Recognizer rec = TinyRecognizer();
  TableRegion table;
  table.center_W = {2.5, 0};
  // Facing a wall 1 m away: the table behind it is never seen.
  const Inspection wall = InspectTable(Frame(1.0f), Camera(), table, rec, InspectParams{});
  EXPECT_FALSE(wall.segmentation.plane_found);
  EXPECT_TRUE(wall.segmentation.objects.empty());
  EXPECT_TRUE(wall.recognitions.empty());
  // No valid depth at all.
  const Inspection nan = InspectTable(Frame(std::numeric_limits<float>::quiet_NaN()), Camera(),
                                      table, rec, InspectParams{});
  EXPECT_EQ(nan.cloud_points, 0);
  EXPECT_FALSE(nan.segmentation.plane_found);
  // A table behind the camera: attention finds no region, nothing is processed.
  table.center_W = {-2.5, 0};
  const Inspection behind = InspectTable(Frame(1.0f), Camera(), table, rec, InspectParams{});
  EXPECT_TRUE(behind.attention.roi.empty());
  EXPECT_EQ(behind.cloud_points, 0);
  // Without attention the whole frame is processed.
  InspectParams whole;
  whole.use_attention = false;
  EXPECT_EQ(InspectTable(Frame(1.0f), Camera(), table, rec, whole).cloud_points, 160 * 120);
}

}  // namespace
}  // namespace seekbench::perception
