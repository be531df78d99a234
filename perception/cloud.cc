#include "perception/cloud.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seekbench::perception {

PointCloud DepthToCloud(const RgbdFrame& frame, const Eigen::Isometry3d& X_TC, int stride,
                        const std::optional<PixelRect>& roi) {
  if (stride < 1) throw std::invalid_argument("DepthToCloud: stride must be >= 1");
  const auto& k = frame.intrinsics;
  const auto& d = frame.depth;
  if (d.width != k.width || d.height != k.height ||
      d.depth_m.size() != static_cast<std::size_t>(d.width) * d.height) {
    throw std::invalid_argument("DepthToCloud: depth size differs from the intrinsics");
  }
  PixelRect r{0, 0, d.width, d.height};
  if (roi) {
    r = {std::max(0, roi->u0), std::max(0, roi->v0), std::min(d.width, roi->u1),
         std::min(d.height, roi->v1)};
  }
  const bool color = frame.rgb.width == d.width && frame.rgb.height == d.height;
  PointCloud cloud;
  cloud.width = d.width;
  if (r.empty()) return cloud;
  const std::size_t n = static_cast<std::size_t>((r.u1 - r.u0) / stride + 1) *
                        static_cast<std::size_t>((r.v1 - r.v0) / stride + 1);
  cloud.points.reserve(n);
  cloud.pixels.reserve(n);
  if (color) cloud.colors.reserve(n);
  const Eigen::Matrix3f R = X_TC.linear().cast<float>();
  const Eigen::Vector3f t = X_TC.translation().cast<float>();
  for (int v = r.v0; v < r.v1; v += stride) {
    for (int u = r.u0; u < r.u1; u += stride) {
      const float z = d.at(u, v);
      if (!(z > 0.0f) || !std::isfinite(z)) continue;  // no return, or NaN
      const Eigen::Vector3f p_C(static_cast<float>((u - k.cx) / k.fx) * z,
                                static_cast<float>((v - k.cy) / k.fy) * z, z);
      cloud.points.push_back(R * p_C + t);
      cloud.pixels.push_back(v * d.width + u);
      if (color) {
        const std::uint8_t* c = frame.rgb.at(u, v);
        cloud.colors.emplace_back(c[0], c[1], c[2]);
      }
    }
  }
  return cloud;
}

}  // namespace seekbench::perception
