#include "perception/laser_cloud.h"

#include <algorithm>
#include <cmath>

namespace seekbench::perception {

Spherical PolarToSpherical(double r_m, double phi_rad, double tilt_rad) {
  // The scan-plane direction (cos phi, sin phi, 0) rotated by the tilt about y is
  // (cos phi cos t, sin phi, -cos phi sin t); read its angles from the motor's z axis.
  const double x = std::cos(phi_rad) * std::cos(tilt_rad);
  const double y = std::sin(phi_rad);
  const double z = -std::cos(phi_rad) * std::sin(tilt_rad);
  return Spherical{r_m, std::atan2(y, x), std::acos(std::clamp(z, -1.0, 1.0))};
}

Eigen::Vector3d SphericalToCartesian(const Spherical& s) {
  return {s.r_m * std::sin(s.inclination_rad) * std::cos(s.azimuth_rad),
          s.r_m * std::sin(s.inclination_rad) * std::sin(s.azimuth_rad),
          s.r_m * std::cos(s.inclination_rad)};
}

PointCloud TiltLinesToCloud(const std::vector<TiltScanLine>& lines, const Eigen::Isometry3d& X_TM) {
  PointCloud cloud;
  for (const auto& line : lines) {
    const LaserScan& s = line.scan;
    for (std::size_t i = 0; i < s.ranges_m.size(); ++i) {
      const double r = s.ranges_m[i];
      if (r <= 0.0 || r > s.range_max_m) continue;
      const double phi = s.angle_min_rad + i * s.angle_increment_rad;
      const Eigen::Vector3d p_M = SphericalToCartesian(PolarToSpherical(r, phi, line.tilt_rad));
      cloud.points.push_back((X_TM * p_M).cast<float>());
    }
  }
  return cloud;
}

}  // namespace seekbench::perception
