#pragma once
/// Depth image to point cloud.

#include <Eigen/Geometry>

#include "core/types.h"

namespace seekbench::perception {

/// Back-projects every `stride`-th pixel with a valid depth into the frame given by X_TC
/// (X_TC maps optical-frame points to the target frame T, e.g. X_WC for world points).
/// Colours come from the RGB image.
PointCloud DepthToCloud(const RgbdFrame& frame, const Eigen::Isometry3d& X_TC, int stride = 1);

}  // namespace seekbench::perception
