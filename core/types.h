#pragma once
/// Plain value types that cross module boundaries: poses, images, clouds, scans, and the
/// agent's Observation/Command. No simulator or third-party vision types appear here.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace seekbench {

/// Planar pose of a mobile base in the world frame W: position (m) and heading (rad).
struct Pose2 {
  double x_m{0.0};
  double y_m{0.0};
  double yaw_rad{0.0};

  Eigen::Vector2d position() const { return {x_m, y_m}; }
  /// 3D pose of the base frame B in W (z = 0).
  Eigen::Isometry3d ToIsometry() const;
};

/// Wraps an angle to (-pi, pi].
double WrapAngle(double a_rad);

/// Pinhole intrinsics in pixels. The optical frame C has +z forward, +x right, +y down.
struct CameraIntrinsics {
  int width{640};
  int height{480};
  double fx{0.0};
  double fy{0.0};
  double cx{0.0};
  double cy{0.0};
  /// Square-pixel intrinsics from a vertical field of view (rad).
  static CameraIntrinsics FromFovy(int width, int height, double fovy_rad);
};

/// 8-bit RGB image, row-major, 3 bytes per pixel, row 0 at the top.
struct RgbImage {
  int width{0};
  int height{0};
  std::vector<std::uint8_t> data;
  const std::uint8_t* at(int u, int v) const { return &data[3 * (v * width + u)]; }
};

/// Metric depth along the optical axis (m), row 0 at the top; 0 means no return.
struct DepthImage {
  int width{0};
  int height{0};
  std::vector<float> depth_m;
  float at(int u, int v) const { return depth_m[v * width + u]; }
};

/// One RGB-D frame as the agent receives it. X_BC is the optical frame in the robot
/// base frame at capture, as the robot's own kinematics (joint encoders) report it.
struct RgbdFrame {
  double stamp_s{0.0};
  CameraIntrinsics intrinsics;
  RgbImage rgb;
  DepthImage depth;
  Eigen::Isometry3d X_BC{Eigen::Isometry3d::Identity()};
};

/// A planar laser scan: ranges (m) at angle_min + i * angle_increment in the sensor frame;
/// a range above range_max_m means no return.
struct LaserScan {
  double stamp_s{0.0};
  double angle_min_rad{0.0};
  double angle_increment_rad{0.0};
  double range_max_m{0.0};
  std::vector<float> ranges_m;
};

/// A 3D point cloud with optional per-point colour and source pixel.
struct PointCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Matrix<std::uint8_t, 3, 1>> colors;  // empty or one per point
  /// Empty, or per point the pixel it came from (v * width + u) in the image of `width`.
  std::vector<std::int32_t> pixels;
  int width{0};
};

/// A pixel rectangle [u0, u1) x [v0, v1).
struct PixelRect {
  int u0{0}, v0{0}, u1{0}, v1{0};
  bool empty() const { return u1 <= u0 || v1 <= v0; }
  int area() const { return empty() ? 0 : (u1 - u0) * (v1 - v0); }
};

/// One scan line of the tilting laser: the scan, the tilt angle and the sensor pose in the
/// base frame at that instant.
struct TiltScanLine {
  LaserScan scan;
  double tilt_rad{0.0};
  Eigen::Isometry3d X_BL{Eigen::Isometry3d::Identity()};
};

/// Joint positions (rad or m) the robot's encoders report.
struct JointState {
  double head_pan_rad{0.0};
  double head_tilt_rad{0.0};
  double laser_tilt_rad{0.0};
  std::vector<double> arm_rad;  // shoulder yaw, shoulder pitch, elbow, wrist
  double gripper_m{0.0};
  /// The finger pads' touch sensors (left, right): the normal force of what each pad touches (N).
  std::array<double, 2> finger_touch_n{0.0, 0.0};
};

/// Everything the agent receives at one control tick. It never contains ground truth.
struct Observation {
  double stamp_s{0.0};
  Pose2 odometry;  // integrated wheel odometry, drifting
  JointState joints;
  LaserScan base_scan;
  std::optional<RgbdFrame> rgbd;         // present only when the previous Command asked for it
  std::vector<TiltScanLine> tilt_lines;  // lines completed since the last tick
};

/// Everything the agent sends back at one control tick.
struct Command {
  double vx_mps{0.0};  // base twist in the base frame
  double vy_mps{0.0};
  double wz_radps{0.0};
  double head_pan_rad{0.0};
  double head_tilt_rad{0.0};
  std::vector<double> arm_rad;  // empty: hold
  double gripper_m{0.04};
  bool request_rgbd{false};
  /// When set, the tilting laser moves to min and sweeps to max at this speed.
  std::optional<Eigen::Vector3d> tilt_sweep_min_max_speed;
};

}  // namespace seekbench
