#pragma once
/// Depth image to point cloud.

#include <Eigen/Geometry>
#include <optional>

#include "core/types.h"

namespace seekbench::perception {

/// Back-projects every `stride`-th pixel with a valid depth (finite and > 0) into the frame
/// given by X_TC (X_TC maps optical-frame points to the target frame T, e.g. X_WC for world
/// points), inside `roi` when given. Colours come from the RGB image; each point records its
/// pixel (PointCloud::pixels).
/// @throws std::invalid_argument on a stride < 1 or a depth image that differs from the
/// intrinsics.
PointCloud DepthToCloud(const RgbdFrame& frame, const Eigen::Isometry3d& X_TC, int stride = 1,
                        const std::optional<PixelRect>& roi = std::nullopt);

}  // namespace seekbench::perception
