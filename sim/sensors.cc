#include "sim/sensors.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace seekbench::sim {

void ApplyDepthNoise(const DepthNoiseParams& p, double fx, DepthImage* depth, Rng* rng) {
  const double fb = fx * p.baseline_m;  // disparity (px) = fb / z
  for (float& z : depth->depth_m) {
    if (z <= 0.0f) continue;
    if (z < p.min_range_m || z > p.max_range_m) {
      z = 0.0f;
      continue;
    }
    if (!p.enabled) continue;
    const double sigma = p.sigma_a_m + p.sigma_b_per_m * (z - 0.4) * (z - 0.4);
    double noisy = z + rng->Normal(0.0, sigma);
    // Quantized to disparity steps; for q > 0 truncating q + 0.5 rounds as std::round does,
    // without its library call (one per pixel).
    const double q = fb / noisy / p.disparity_step_px;
    const double disparity =
        q > 0 && q < 1e15
            ? static_cast<double>(static_cast<std::int64_t>(q + 0.5)) * p.disparity_step_px
            : 0.0;
    noisy = disparity > 0 ? fb / disparity : 0.0;
    z = (noisy < p.min_range_m || noisy > p.max_range_m) ? 0.0f : static_cast<float>(noisy);
  }
}

HeadCamera::HeadCamera(const World& world, const robots::ShellyParams& robot, GlBackend backend,
                       int width, int height, DepthNoiseParams noise)
    : robot_(robot),
      renderer_(world.model(), backend, width, height),
      camera_id_(world.CameraId(robots::ShellyNames::kCamera)),
      intrinsics_(CameraIntrinsics::FromFovy(width, height, robot.camera_fovy_rad)),
      noise_(noise) {
  if (camera_id_ < 0) throw std::runtime_error("model has no head camera");
}

RgbdFrame HeadCamera::Capture(const World& world, Rng* noise_rng) {
  renderer_.Render(world.data(), camera_id_, RenderRequest{}, &scratch_);
  RgbdFrame f;
  f.stamp_s = world.time_s();
  f.intrinsics = intrinsics_;
  f.rgb = scratch_.rgb;
  f.depth = scratch_.depth;
  ApplyDepthNoise(noise_, intrinsics_.fx, &f.depth, noise_rng);
  const JointState j = world.ReadJoints();
  f.X_BC = robots::HeadCameraInBase(robot_, j.head_pan_rad, j.head_tilt_rad);
  return f;
}

std::vector<std::int32_t> HeadCamera::CaptureGeomIds(const World& world) {
  RenderRequest what;
  what.rgb = false;
  what.depth = false;
  what.segmentation = true;
  renderer_.Render(world.data(), camera_id_, what, &scratch_);
  return scratch_.segmentation;
}

namespace {

// mj_ray's own filter (MuJoCo 2.2, engine_ray.c): no excluded body, visible, in a seen group.
bool RayEliminated(const mjModel* m, int g, const mjtByte* groups) {
  const int mat = m->geom_matid[g];
  if (mat < 0 ? m->geom_rgba[4 * g + 3] == 0 : m->mat_rgba[4 * mat + 3] == 0) return true;
  return groups[std::clamp(m->geom_group[g], 0, mjNGROUP - 1)] == 0;
}

// A geom that some beam of the scan may hit: its beams are those within `half_width_rad` of
// `bearing_rad` in the laser frame (half_width >= pi: every beam).
struct BeamCandidate {
  int geom;
  double bearing_rad, half_width_rad;
};

// Every beam of a scan lies in the laser's xy plane through its origin, so a geom whose
// bounding sphere misses that plane, lies wholly beyond the range or outside a beam's bearing
// is never hit by it. The bounds are conservative (MuJoCo's own broad phase trusts the same
// spheres), so testing only the candidates gives mj_ray's ranges exactly.
std::vector<BeamCandidate> ScanCandidates(const mjModel* m, const mjData* d,
                                          const Eigen::Isometry3d& X_WL, double range_max_m,
                                          const mjtByte* groups) {
  constexpr double kMargin = 1e-6;
  std::vector<BeamCandidate> out;
  const Eigen::Matrix3d R_LW = X_WL.linear().transpose();
  for (int g = 0; g < m->ngeom; ++g) {
    if (RayEliminated(m, g, groups)) continue;
    const double rb = m->geom_rbound[g];
    if (!(rb > 0)) {  // planes have no bounding sphere
      out.push_back({g, 0.0, 4 * M_PI});
      continue;
    }
    const Eigen::Vector3d c_L =
        R_LW * (Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g) - X_WL.translation());
    if (std::abs(c_L.z()) > rb + kMargin || c_L.norm() - rb > range_max_m + kMargin) continue;
    const double r_plane = std::sqrt(std::max(0.0, rb * rb - c_L.z() * c_L.z())) + kMargin;
    const double d_plane = std::hypot(c_L.x(), c_L.y());
    if (d_plane <= r_plane) {
      out.push_back({g, 0.0, 4 * M_PI});
      continue;
    }
    out.push_back({g, std::atan2(c_L.y(), c_L.x()), std::asin(r_plane / d_plane) + kMargin});
  }
  return out;
}

// |a - b| wrapped to [0, pi], for a, b within [-2 pi, 2 pi].
double AngleGap(double a, double b) {
  double gap = std::abs(a - b);
  while (gap > M_PI) gap = std::abs(gap - 2 * M_PI);
  return gap;
}

}  // namespace

LaserScan CastScan(const World& world, const Eigen::Isometry3d& X_WL, const LaserParams& p,
                   double stamp_s, Rng* rng) {
  LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.angle_min_rad = -0.5 * p.fov_rad;
  scan.angle_increment_rad = p.increment_rad;
  scan.range_max_m = p.range_max_m;
  const int n = static_cast<int>(std::lround(p.fov_rad / p.increment_rad)) + 1;
  scan.ranges_m.resize(n);
  const mjtByte groups[mjNGROUP] = {1, 1, 0, 0, 0, 0};
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const std::vector<BeamCandidate> candidates = ScanCandidates(m, d, X_WL, p.range_max_m, groups);
  const Eigen::Vector3d origin = X_WL.translation();
  const mjtNum pnt[3] = {origin.x(), origin.y(), origin.z()};
  for (int i = 0; i < n; ++i) {
    const double a = scan.angle_min_rad + i * p.increment_rad;
    const Eigen::Vector3d dir = X_WL.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    const mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
    // The nearest hit, as mj_ray dispatches and keeps it.
    double r = -1;
    for (const BeamCandidate& c : candidates) {
      if (c.half_width_rad < M_PI && AngleGap(a, c.bearing_rad) > c.half_width_rad) continue;
      const int g = c.geom;
      double hit;
      if (m->geom_type[g] == mjGEOM_MESH) {
        hit = mj_rayMesh(m, d, g, pnt, vec);
      } else if (m->geom_type[g] == mjGEOM_HFIELD) {
        hit = mj_rayHfield(m, d, g, pnt, vec);
      } else {
        hit = mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g, pnt,
                          vec, m->geom_type[g]);
      }
      if (hit >= 0 && (hit < r || r < 0)) r = hit;
    }
    if (r < 0 || r > p.range_max_m) {
      scan.ranges_m[i] = static_cast<float>(p.range_max_m + 1.0);
    } else {
      scan.ranges_m[i] = static_cast<float>(std::max(0.0, r + rng->Normal(0.0, p.range_sigma_m)));
    }
  }
  return scan;
}

TiltingLaser::TiltingLaser(const robots::ShellyParams& robot, LaserParams params,
                           double line_period_s)
    : robot_(robot), params_(params), line_period_s_(line_period_s) {}

void TiltingLaser::MoveToAndSweepAtSpeed(double min_rad, double max_rad, double speed_rad_s) {
  if (!(min_rad < max_rad) || speed_rad_s <= 0) {
    throw std::invalid_argument("MoveToAndSweepAtSpeed: need min < max and speed > 0");
  }
  min_rad_ = std::max(min_rad, -robot_.tilt_laser_limit_rad);
  max_rad_ = std::min(max_rad, robot_.tilt_laser_limit_rad);
  speed_ = speed_rad_s;
  phase_ = Phase::kMovingToStart;
  target_ = min_rad_;
}

void TiltingLaser::Update(World* world, Rng* rng, std::vector<TiltScanLine>* out) {
  const double t = world->time_s();
  const double dt = t - last_t_;
  last_t_ = t;
  if (phase_ == Phase::kIdle) return;
  const double tilt = world->ReadJoints().laser_tilt_rad;
  if (phase_ == Phase::kMovingToStart) {
    world->SetLaserTiltTarget(min_rad_);
    if (std::abs(tilt - min_rad_) < 0.01) {
      phase_ = Phase::kSweeping;
      target_ = min_rad_;
      next_line_s_ = t;
    }
    return;
  }
  // Sweeping: the motor target ramps at the sweep speed.
  target_ = std::min(max_rad_, target_ + speed_ * dt);
  world->SetLaserTiltTarget(target_);
  if (t + 1e-9 >= next_line_s_) {
    next_line_s_ += line_period_s_;
    const Eigen::Isometry3d X_BL = robots::TiltLaserInBase(robot_, tilt);
    const Eigen::Isometry3d X_WL = world->BasePose().ToIsometry() * X_BL;
    TiltScanLine line;
    line.scan = CastScan(*world, X_WL, params_, t, rng);
    line.tilt_rad = tilt;
    line.X_BL = X_BL;
    out->push_back(std::move(line));
  }
  if (target_ >= max_rad_ && std::abs(tilt - max_rad_) < 0.01) phase_ = Phase::kIdle;
}

void Odometry::Update(const Pose2& true_pose, Rng* rng) {
  // Increment in the previous true base frame.
  const double dx = true_pose.x_m - last_true_.x_m, dy = true_pose.y_m - last_true_.y_m;
  const double c = std::cos(last_true_.yaw_rad), s = std::sin(last_true_.yaw_rad);
  const double fwd = c * dx + s * dy, left = -s * dx + c * dy;
  const double dyaw = WrapAngle(true_pose.yaw_rad - last_true_.yaw_rad);
  last_true_ = true_pose;
  const double dist = std::hypot(fwd, left);
  if (dist < 1e-9 && std::abs(dyaw) < 1e-9) return;
  const double k_t = 1.0 + rng->Normal(0.0, p_.translation_noise);
  const double k_r = 1.0 + rng->Normal(0.0, p_.rotation_noise);
  const double f2 = fwd * k_t, l2 = left * k_t;
  const double dyaw2 = dyaw * k_r + p_.drift_yaw_per_m * dist;
  const double ce = std::cos(estimate_.yaw_rad), se = std::sin(estimate_.yaw_rad);
  estimate_.x_m += ce * f2 - se * l2;
  estimate_.y_m += se * f2 + ce * l2;
  estimate_.yaw_rad = WrapAngle(estimate_.yaw_rad + dyaw2);
}

}  // namespace seekbench::sim
