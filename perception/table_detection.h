#pragma once
/// Looking for tables (thesis ch. 8 sec. V-A): planes parallel to the floor between 0.40 and
/// 1.10 m, found by RANSAC in a 1 cm downsampled cloud, repeatedly until no plane is left.
/// Each plane's inliers are rasterized top-down, closed (gaps of far, sparse views) and opened
/// (a wall crossing the height band leaves a thin strip of inliers, which opening removes);
/// each connected part left is one table.

#include <Eigen/Core>
#include <vector>

#include "core/types.h"
#include "perception/tabletop.h"

namespace seekbench::perception {

struct TableDetectionParams {
  double min_height_m{0.40};
  double max_height_m{1.10};
  double leaf_m{0.01};       // voxel grid before RANSAC
  double inlier_m{0.012};    // half thickness of a plane
  double max_tilt_deg{5.0};  // of the plane normal from vertical
  int max_iterations{200};   // RANSAC
  int min_points{120};       // per plane and per table, after downsampling
  double close_m{0.05};      // gaps closed in the top-down raster
  double min_width_m{0.08};  // parts narrower than this are opened away (wall strips)
  double min_area_m2{0.05};  // convex hull area: smaller planes are object tops
  int max_planes{8};

  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
  /// Every tunable with its range (core/params.h).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("min_height_m", &min_height_m, 0.0, 3.0);
    a->Visit("max_height_m", &max_height_m, 0.0, 3.0);
    a->Visit("leaf_m", &leaf_m, 0.001, 1.0);
    a->Visit("inlier_m", &inlier_m, 0.001, 1.0);
    a->Visit("max_tilt_deg", &max_tilt_deg, 0.0, 45.0);
    a->Visit("max_iterations", &max_iterations, 1, 2000);
    a->Visit("min_points", &min_points, 1, 1200);
    a->Visit("close_m", &close_m, 0.0, 1.0);
    a->Visit("min_width_m", &min_width_m, 0.0, 1.0);
    a->Visit("min_area_m2", &min_area_m2, 0.0, 1.0);
    a->Visit("max_planes", &max_planes, 1, 80);
  }
};

struct DetectedTable {
  double height_m{0};
  Eigen::Vector4d plane{0, 0, 1, 0};    // a x + b y + c z + d = 0, normal up
  std::vector<Eigen::Vector2d> hull_W;  // convex hull of the inliers, counter-clockwise
  double area_m2{0};
  /// Minimum-area rectangle around the hull: centre, heading of the long side, extents.
  Eigen::Vector2d center_W{0, 0};
  double yaw_rad{0};
  double length_m{0}, width_m{0};
  int inliers{0};  // downsampled points in this part
};

/// Tables in a world-frame cloud, ordered by height (in 2 cm steps) then x. An empty cloud gives
/// none.
std::vector<DetectedTable> DetectTables(const PointCloud& cloud_W,
                                        const TableDetectionParams& params);

/// The index of the known table a detection belongs to (its centre inside the known
/// footprint grown by `margin_m`, heights within `max_height_error_m`; the nearest centre
/// among several), or -1.
int AssociateTable(const DetectedTable& detected, const std::vector<TableRegion>& known,
                   double margin_m = 0.2, double max_height_error_m = 0.08);

}  // namespace seekbench::perception
