#pragma once
/// Tilting-laser scan lines to a 3D point cloud (thesis ch. 2 sec. "coordinate systems
/// conversion"): polar (r, phi) from the 2D laser plus the motor's tilt give spherical
/// (r, azimuth, inclination) in the motor frame M, then Cartesian by ch. 2 eq. 1.

#include <Eigen/Geometry>

#include "core/types.h"

namespace seekbench::perception {

/// Spherical coordinates of a laser return in the motor frame.
struct Spherical {
  double r_m, azimuth_rad, inclination_rad;
};

/// Polar (r, phi) in the scan plane tilted by `tilt_rad` about the motor's y axis.
Spherical PolarToSpherical(double r_m, double phi_rad, double tilt_rad);
/// Ch. 2 eq. 1: x = r sin(theta) cos(phi), y = r sin(theta) sin(phi), z = r cos(theta).
Eigen::Vector3d SphericalToCartesian(const Spherical& s);

/// All valid returns of `lines` in frame T: X_TM maps motor-frame points to T (e.g. X_WB * X_BM).
PointCloud TiltLinesToCloud(const std::vector<TiltScanLine>& lines, const Eigen::Isometry3d& X_TM);

}  // namespace seekbench::perception
