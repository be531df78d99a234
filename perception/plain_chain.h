#pragma once
/// The plain PCL tutorial chain over a whole frame, the baseline `seekbench bench perception`
/// measures the project's pipeline against: 1 cm voxel grid, planes removed by RANSAC until
/// 30% of the points are left (the first horizontal one at table height is the table), its
/// projected convex hull, the prism above it, Euclidean clustering at 2 cm, and per cluster
/// normals, VFH and a kd-tree lookup in the recognizer's database.

#include <vector>

#include "core/types.h"
#include "perception/recognizer.h"

namespace seekbench::perception {

struct PlainChainCluster {
  Eigen::Vector3d centroid_W{0, 0, 0};
  int num_points{0};
  std::string label;  // the VFH database's nearest label
};

struct PlainChainResult {
  bool table_found{false};
  double table_height_m{0};
  std::vector<PlainChainCluster> clusters;
};

/// @param viewpoint_W the camera position (for normals and VFH).
PlainChainResult RunPlainPclChain(const PointCloud& cloud_W, const Eigen::Vector3d& viewpoint_W,
                                  const Recognizer& recognizer);

}  // namespace seekbench::perception
