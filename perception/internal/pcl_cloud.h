#pragma once
/// PCL conversions for perception/'s own .cc files only (keeps PCL out of public headers).

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

#include "core/types.h"

namespace seekbench::perception::internal {

/// Silences PCL's console (RANSAC finding no model is an expected outcome here, reported
/// through results, not stderr). Idempotent.
void QuietPcl();

/// The VFH's 308 bins scaled to unit L1 mass, so views with many and few points compare.
std::vector<float> UnitVfh(const pcl::VFHSignature308& signature);

/// Points (and colours when present) as a PCL cloud, in the same order.
pcl::PointCloud<pcl::PointXYZRGB>::Ptr ToPcl(const PointCloud& cloud);
/// The subset `indices` of `cloud` as a PCL cloud of positions.
pcl::PointCloud<pcl::PointXYZ>::Ptr ToPclXyz(const PointCloud& cloud,
                                             const std::vector<int>& indices);

/// Points of `cloud` (only `indices` when given) projected onto `plane`, and their 2D convex
/// hull (fewer than 3 points when degenerate).
struct PlaneHull {
  pcl::PointCloud<pcl::PointXYZ>::Ptr projected, hull;
};
PlaneHull ProjectAndHull(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud,
                         const pcl::PointIndices::Ptr& indices,
                         const pcl::ModelCoefficients::Ptr& plane);

}  // namespace seekbench::perception::internal
