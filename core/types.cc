#include "core/types.h"

#include <cmath>

namespace seekbench {

Eigen::Isometry3d Pose2::ToIsometry() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  X.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

double WrapAngle(double a_rad) {
  a_rad = std::fmod(a_rad + M_PI, 2.0 * M_PI);
  if (a_rad <= 0.0) a_rad += 2.0 * M_PI;
  return a_rad - M_PI;
}

CameraIntrinsics CameraIntrinsics::FromFovy(int width, int height, double fovy_rad) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fy = 0.5 * height / std::tan(0.5 * fovy_rad);
  k.fx = k.fy;
  k.cx = 0.5 * width - 0.5;
  k.cy = 0.5 * height - 0.5;
  return k;
}

}  // namespace seekbench
