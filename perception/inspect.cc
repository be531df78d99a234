#include "perception/inspect.h"

#include <algorithm>
#include <cmath>

#include "perception/cloud.h"
#include "perception/object_features.h"

namespace seekbench::perception {

SegmentedView SegmentView(const RgbdFrame& frame, const Eigen::Isometry3d& X_WC,
                          const TableRegion& table, const InspectParams& params) {
  SegmentedView out;
  out.attention = AttendTable(table, frame.intrinsics, X_WC, params.attention);
  std::optional<PixelRect> roi;
  if (params.use_attention) {
    if (out.attention.roi.empty()) return out;  // nothing of the table in the image
    roi = out.attention.roi;
  }
  out.cloud = DepthToCloud(frame, X_WC, params.cloud_stride, roi);
  TabletopParams tp = params.tabletop;
  const double spacing =
      out.attention.distance_m * params.cloud_stride / std::max(1.0, frame.intrinsics.fy);
  tp.cluster_tolerance_m = std::max(tp.cluster_tolerance_m, 2.5 * spacing);
  // At least the points of a 4 cm square at this spacing, at most the parameter.
  const double square = 0.04 / std::max(spacing, 1e-4);
  tp.min_cluster_points = std::clamp(static_cast<int>(square * square), 8, tp.min_cluster_points);
  out.segmentation = SegmentTabletop(out.cloud, table, tp);
  return out;
}

Inspection InspectTable(const RgbdFrame& frame, const Eigen::Isometry3d& X_WC,
                        const TableRegion& table, const Recognizer& recognizer,
                        const InspectParams& params) {
  SegmentedView view = SegmentView(frame, X_WC, table, params);
  Inspection out;
  out.attention = view.attention;
  out.cloud_points = static_cast<int>(view.cloud.points.size());
  const Eigen::Vector3d viewpoint = X_WC.translation();
  for (const auto& o : view.segmentation.objects) {
    const ObjectFeatures f =
        ComputeFeatures(view.cloud, o, viewpoint, frame.rgb, recognizer.feature_params());
    out.recognitions.push_back(recognizer.Recognize(f, params.recognizer));
  }
  out.segmentation = std::move(view.segmentation);
  return out;
}

}  // namespace seekbench::perception
