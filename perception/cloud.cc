#include "perception/cloud.h"

#include <stdexcept>

namespace seekbench::perception {

PointCloud DepthToCloud(const RgbdFrame& frame, const Eigen::Isometry3d& X_TC, int stride) {
  if (stride < 1) throw std::invalid_argument("DepthToCloud: stride must be >= 1");
  const auto& k = frame.intrinsics;
  const auto& d = frame.depth;
  if (d.width != k.width || d.height != k.height) {
    throw std::invalid_argument("DepthToCloud: depth size differs from the intrinsics");
  }
  const bool color = frame.rgb.width == d.width && frame.rgb.height == d.height;
  PointCloud cloud;
  cloud.points.reserve(static_cast<std::size_t>(d.width / stride) * (d.height / stride));
  const Eigen::Matrix3f R = X_TC.linear().cast<float>();
  const Eigen::Vector3f t = X_TC.translation().cast<float>();
  for (int v = 0; v < d.height; v += stride) {
    for (int u = 0; u < d.width; u += stride) {
      const float z = d.at(u, v);
      if (z <= 0.0f) continue;
      const Eigen::Vector3f p_C(static_cast<float>((u - k.cx) / k.fx) * z,
                                static_cast<float>((v - k.cy) / k.fy) * z, z);
      cloud.points.push_back(R * p_C + t);
      if (color) {
        const std::uint8_t* c = frame.rgb.at(u, v);
        cloud.colors.emplace_back(c[0], c[1], c[2]);
      }
    }
  }
  return cloud;
}

}  // namespace seekbench::perception
