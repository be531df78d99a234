#pragma once
/// Simulated sensors over a World: the head RGB-D camera (with a Kinect-like depth noise
/// model), the base 2D laser, the tilting 2D laser of thesis ch. 2, and wheel odometry.

#include <optional>
#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "robots/shelly.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace seekbench::sim {

/// Kinect-like depth noise: axial sigma(z) = a + b (z - 0.4)^2 (Nguyen et al. 2012),
/// disparity quantization, and no return outside [min_range_m, max_range_m].
struct DepthNoiseParams {
  bool enabled{true};
  double sigma_a_m{0.0012};
  double sigma_b_per_m{0.0019};
  double baseline_m{0.075};
  double disparity_step_px{0.125};
  double min_range_m{0.5};
  double max_range_m{4.5};
};

/// Applies the noise model in place (fx in pixels sets the disparity scale).
void ApplyDepthNoise(const DepthNoiseParams& p, double fx, DepthImage* depth, Rng* rng);

class HeadCamera {
 public:
  HeadCamera(const World& world, const robots::ShellyParams& robot, GlBackend backend, int width,
             int height, DepthNoiseParams noise);
  /// One frame at the current state; X_BC comes from the encoder-reported head joints.
  RgbdFrame Capture(const World& world, Rng* noise_rng);
  /// The model geom id seen at each pixel (-1: none) at the current state, aligned with
  /// Capture's images: ground truth for the judge and perception evaluation only.
  std::vector<std::int32_t> CaptureGeomIds(const World& world);
  Renderer& renderer() { return renderer_; }

 private:
  robots::ShellyParams robot_;
  Renderer renderer_;
  int camera_id_;
  CameraIntrinsics intrinsics_;
  DepthNoiseParams noise_;
  RenderedFrame scratch_;
};

struct LaserParams {
  double fov_rad{270.0 * M_PI / 180.0};
  double increment_rad{0.25 * M_PI / 180.0};
  double range_max_m{30.0};
  double range_sigma_m{0.01};
};

/// Casts the scan of a planar laser at X_WL with mj_ray, seeing scenery and objects but never
/// the robot's own geoms (geom group 2) or collision proxies (group 3).
LaserScan CastScan(const World& world, const Eigen::Isometry3d& X_WL, const LaserParams& p,
                   double stamp_s, Rng* rng);

/// The 2D laser on a tilting motor (thesis ch. 2). MoveToAndSweepAtSpeed drives the motor to
/// min, then sweeps to max at the given speed; while sweeping it yields one scan line every
/// line_period_s with the sensor pose at that instant.
class TiltingLaser {
 public:
  TiltingLaser(const robots::ShellyParams& robot, LaserParams params, double line_period_s = 0.025);
  void MoveToAndSweepAtSpeed(double min_rad, double max_rad, double speed_rad_s);
  bool sweeping() const { return phase_ != Phase::kIdle; }
  /// Called once per physics step: drives the motor target and, when a line is due,
  /// appends it to `out`.
  void Update(World* world, Rng* rng, std::vector<TiltScanLine>* out);

 private:
  enum class Phase { kIdle, kMovingToStart, kSweeping };
  robots::ShellyParams robot_;
  LaserParams params_;
  double line_period_s_;
  Phase phase_{Phase::kIdle};
  double min_rad_{0}, max_rad_{0}, speed_{0}, target_{0}, next_line_s_{0}, last_t_{0};
};

/// Wheel odometry: integrates the true base motion with multiplicative noise on each
/// increment (translation and rotation), so its error grows with distance travelled.
struct OdometryParams {
  double translation_noise{0.01};  // sigma of relative error per metre
  double rotation_noise{0.01};     // sigma of relative error per radian
  double drift_yaw_per_m{0.002};   // systematic yaw drift (rad per metre)
};

class Odometry {
 public:
  Odometry(const Pose2& start, OdometryParams params)
      : estimate_(start), last_true_(start), p_(params) {}
  /// Integrates the motion from the last true pose to `true_pose`.
  void Update(const Pose2& true_pose, Rng* rng);
  const Pose2& estimate() const { return estimate_; }

 private:
  Pose2 estimate_;
  Pose2 last_true_;
  OdometryParams p_;
};

}  // namespace seekbench::sim
