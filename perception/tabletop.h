#pragma once
/// Tabletop segmentation (thesis ch. 4 sec. 3.2, "cognitive subtraction"): find the table's
/// plane near its prior height, keep what stands on it inside its footprint, and split that
/// into clusters, one per object candidate.

#include <Eigen/Core>
#include <vector>

#include "core/types.h"

namespace seekbench::perception {

/// What the agent knows of a table a priori (from its map), in W.
struct TableRegion {
  Eigen::Vector2d center_W{0, 0};
  double yaw_rad{0};
  double length_m{1.2};
  double width_m{0.6};
  double height_m{0.75};  // prior height of the top surface
};

struct TabletopParams {
  double plane_search_m{0.12};   // search the plane within prior height +- this
  double plane_inlier_m{0.012};  // half thickness of the plane slab
  double min_plane_points{200};
  double above_plane_m{0.008};  // object points start this far above the plane
  double max_object_height_m{0.45};
  double footprint_margin_m{0.06};  // grow the footprint (pose error, overhangs)
  double cluster_voxel_m{0.01};     // Euclidean clustering tolerance
  int min_cluster_points{40};
  double min_cluster_thickness_m{0.004};  // thinner clusters are grazing-angle fragments
};

/// One segmented object candidate.
struct ObjectCandidate {
  Eigen::Vector3d centroid_W{0, 0, 0};
  /// Oriented footprint extents (major >= minor) and height above the plane, in m.
  Eigen::Vector3d extent_m{0, 0, 0};
  double yaw_rad{0};                  // direction of the major axis in W
  Eigen::Vector3f mean_rgb{0, 0, 0};  // in [0, 1]
  int num_points{0};
  std::vector<int> point_indices;  // into the input cloud
};

struct TabletopResult {
  bool plane_found{false};
  double plane_height_m{0};
  int plane_inliers{0};
  std::vector<ObjectCandidate> objects;
};

/// @param cloud_W points in the world frame (with colours if available).
TabletopResult SegmentTabletop(const PointCloud& cloud_W, const TableRegion& table,
                               const TabletopParams& params);

}  // namespace seekbench::perception
