#include "perception/attention.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace seekbench::perception {

void AttentionParams::Validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("attention: " + what); };
  if (!(min_contour_fraction >= 0 && min_contour_fraction <= 1))
    fail("min_contour_fraction must be in [0, 1]");
  if (!(max_distance_m > 0)) fail("max_distance_m must be > 0");
  if (!(max_object_height_m >= 0)) fail("max_object_height_m must be >= 0");
  if (contour_samples < 4) fail("contour_samples must be >= 4");
  if (margin_px < 0) fail("margin_px must be >= 0");
}

Attention AttendTable(const TableRegion& table, const CameraIntrinsics& K,
                      const Eigen::Isometry3d& X_WC, const AttentionParams& p) {
  p.Validate();
  Attention a;
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  const Eigen::Vector3d centre(table.center_W.x(), table.center_W.y(), table.height_m);
  a.distance_m = (X_WC.translation() - centre).norm();
  const double c = std::cos(table.yaw_rad), s = std::sin(table.yaw_rad);
  const double hl = 0.5 * table.length_m, hw = 0.5 * table.width_m;
  const double perimeter = 4 * (hl + hw);
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
  int inside = 0;
  auto project = [&](const Eigen::Vector3d& p_W, bool* in_image) {
    const Eigen::Vector3d q = X_CW * p_W;
    *in_image = false;
    if (q.z() < 0.05) return;
    const double u = K.fx * q.x() / q.z() + K.cx, v = K.fy * q.y() / q.z() + K.cy;
    *in_image = u >= 0 && u < K.width && v >= 0 && v < K.height;
    if (*in_image) {
      u0 = std::min(u0, u), u1 = std::max(u1, u);
      v0 = std::min(v0, v), v1 = std::max(v1, v);
    }
  };
  for (int i = 0; i < p.contour_samples; ++i) {
    // A point at arc length t along the rectangle's contour, in the table frame.
    double t = perimeter * i / p.contour_samples, x, y;
    if (t < 2 * hl) {
      x = -hl + t, y = -hw;
    } else if ((t -= 2 * hl) < 2 * hw) {
      x = hl, y = -hw + t;
    } else if ((t -= 2 * hw) < 2 * hl) {
      x = hl - t, y = hw;
    } else {
      t -= 2 * hl;
      x = -hl, y = hw - t;
    }
    const Eigen::Vector3d p_W(centre.x() + c * x - s * y, centre.y() + s * x + c * y,
                              table.height_m);
    bool in;
    project(p_W, &in);
    inside += in;
    project(p_W + Eigen::Vector3d(0, 0, p.max_object_height_m), &in);
  }
  a.contour_fraction = static_cast<double>(inside) / p.contour_samples;
  a.in_view = a.contour_fraction >= p.min_contour_fraction && a.distance_m <= p.max_distance_m;
  if (u1 >= u0) {
    a.roi = {std::max(0, static_cast<int>(std::floor(u0)) - p.margin_px),
             std::max(0, static_cast<int>(std::floor(v0)) - p.margin_px),
             std::min(K.width, static_cast<int>(std::ceil(u1)) + 1 + p.margin_px),
             std::min(K.height, static_cast<int>(std::ceil(v1)) + 1 + p.margin_px)};
  }
  return a;
}

}  // namespace seekbench::perception
