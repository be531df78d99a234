#pragma once
/// Tabletop segmentation (thesis ch. 4 sec. 3.2 "cognitive subtraction", ch. 8 sec. V-B): find
/// the table's plane by RANSAC near its prior height, project the inliers onto it, take their
/// convex hull, keep the points in a prism above it, and split those by Euclidean clustering,
/// one cluster per object candidate, each back-projected to an image region.

#include <Eigen/Core>
#include <cmath>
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

  /// From a map's table: the top's centre and heading, its extents and height.
  static TableRegion Of(const Pose2& pose, double length_m, double width_m, double height_m) {
    return {pose.position(), pose.yaw_rad, length_m, width_m, height_m};
  }
  /// Whether `p_W` lies over the top (grown by `margin_m` on every side), seen from above.
  bool Contains(const Eigen::Vector2d& p_W, double margin_m = 0.0) const {
    const Eigen::Vector2d d = p_W - center_W;
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return std::abs(c * d.x() + s * d.y()) <= 0.5 * length_m + margin_m &&
           std::abs(-s * d.x() + c * d.y()) <= 0.5 * width_m + margin_m;
  }
};

struct TabletopParams {
  double plane_search_m{0.12};   // search the plane within prior height +- this
  double plane_inlier_m{0.012};  // half thickness of the plane slab (RANSAC threshold)
  double max_tilt_deg{5.0};      // of the plane normal from vertical
  int ransac_iterations{100};
  int min_plane_points{150};
  double above_plane_m{0.008};  // object points start this far above the plane
  double max_object_height_m{0.45};
  double footprint_margin_m{0.06};   // grow the prior footprint (pose error, overhangs)
  double cluster_tolerance_m{0.01};  // Euclidean clustering
  int min_cluster_points{40};
  double min_cluster_thickness_m{0.004};  // thinner clusters are grazing-angle fragments
  /// A cluster this far above the plane rests on the clusters under it (seen apart where the
  /// part between them is hidden).
  double floating_m{0.015};
  /// A cluster whose footprint's major extent exceeds this is flagged as merged (objects
  /// touching each other).
  double max_object_extent_m{0.5};

  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
  /// Every tunable with its range (core/params.h).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("plane_search_m", &plane_search_m, 0.0, 1.2);
    a->Visit("plane_inlier_m", &plane_inlier_m, 0.001, 0.05);
    a->Visit("max_tilt_deg", &max_tilt_deg, 0.0, 45.0);
    a->Visit("ransac_iterations", &ransac_iterations, 1, 1000);
    a->Visit("min_plane_points", &min_plane_points, 1, 1500);
    a->Visit("above_plane_m", &above_plane_m, 0.0, 1.0);
    a->Visit("max_object_height_m", &max_object_height_m, 0.0, 4.5);
    a->Visit("footprint_margin_m", &footprint_margin_m, 0.0, 1.0);
    a->Visit("cluster_tolerance_m", &cluster_tolerance_m, 0.002, 0.1);
    a->Visit("min_cluster_points", &min_cluster_points, 1, 100000);
    a->Visit("min_cluster_thickness_m", &min_cluster_thickness_m, 0.0, 1.0);
    a->Visit("floating_m", &floating_m, 0.0, 1.0);
    a->Visit("max_object_extent_m", &max_object_extent_m, 0.0, 5.0);
  }
};

/// One segmented object candidate.
struct ObjectCandidate {
  Eigen::Vector3d centroid_W{0, 0, 0};
  /// Oriented footprint extents (major >= minor) and height above the plane, in m.
  Eigen::Vector3d extent_m{0, 0, 0};
  double yaw_rad{0};                  // direction of the major axis in W
  Eigen::Vector3f mean_rgb{0, 0, 0};  // in [0, 1]
  int num_points{0};
  std::vector<int> point_indices;         // into the input cloud
  std::vector<Eigen::Vector3f> points_W;  // the same points, in W
  /// The cluster's image region (when the cloud records pixels) and its pixels.
  PixelRect image_roi;
  std::vector<std::int32_t> pixels;
  bool merged{false};  // larger than one object: several touching ones, probably
};

struct TabletopResult {
  bool plane_found{false};
  double plane_height_m{0};
  int plane_inliers{0};
  std::vector<Eigen::Vector2d> hull_W;  // convex hull of the projected plane inliers
  std::vector<ObjectCandidate> objects;
};

/// @param cloud_W points in the world frame (with colours and pixels if available). Empty or
/// all-invalid clouds give no plane and no objects.
TabletopResult SegmentTabletop(const PointCloud& cloud_W, const TableRegion& table,
                               const TabletopParams& params);

}  // namespace seekbench::perception
