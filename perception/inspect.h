#pragma once
/// The geometry-aware inspection of one table from one RGB-D frame (thesis ch. 8 and ch. 4
/// sec. 3.1-3.3): cognitive attention crops the frame to the table, the tabletop segmentation
/// splits what stands on it, and every candidate is recognized with its pose in the world.

#include <Eigen/Geometry>
#include <vector>

#include "core/types.h"
#include "perception/attention.h"
#include "perception/recognizer.h"
#include "perception/tabletop.h"

namespace seekbench::perception {

struct InspectParams {
  AttentionParams attention;
  TabletopParams tabletop;
  RecognizerParams recognizer;
  int cloud_stride{2};
  /// Crop to the table's image region (cognitive attention); false processes the whole frame.
  bool use_attention{true};
};

/// Attention and segmentation of one view, with the cloud they refer to.
struct SegmentedView {
  Attention attention;
  PointCloud cloud;  // the (cropped) cloud in the world frame
  TabletopResult segmentation;
};

/// The clustering tolerance and minimum cluster size follow the point spacing at the table's
/// distance (distance x stride / focal length): at least the parameters' metric tolerance,
/// and at least 2.5 spacings, so far or low-resolution views do not shatter objects.
SegmentedView SegmentView(const RgbdFrame& frame, const Eigen::Isometry3d& X_WC,
                          const TableRegion& table, const InspectParams& params);

struct Inspection {
  Attention attention;
  TabletopResult segmentation;
  /// One per segmentation.objects, in the same order.
  std::vector<Recognition> recognitions;
  int cloud_points{0};  // points the segmentation processed
};

/// @param X_WC the camera's optical frame in the world as the robot estimates it.
Inspection InspectTable(const RgbdFrame& frame, const Eigen::Isometry3d& X_WC,
                        const TableRegion& table, const Recognizer& recognizer,
                        const InspectParams& params);

}  // namespace seekbench::perception
