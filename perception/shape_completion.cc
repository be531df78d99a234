#include "perception/shape_completion.h"

#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "perception/internal/pcl_cloud.h"

namespace seekbench::perception {
namespace {

double SignedPow(double v, double e) { return std::copysign(std::pow(std::abs(v), e), v); }

// F of eq. 1 at `s`, a point in the superquadric's own frame.
double InsideOutsideInFrame(const Superquadric& q, const Eigen::Vector3d& s) {
  const double x = std::pow(std::abs(s.x() / q.scale_m.x()), 2.0 / q.e2);
  const double y = std::pow(std::abs(s.y() / q.scale_m.y()), 2.0 / q.e2);
  const double z = std::pow(std::abs(s.z() / q.scale_m.z()), 2.0 / q.e1);
  return std::pow(x + y, q.e2 / q.e1) + z;
}

// ---- Visibility: what the camera saw along each ray ------------------------------------------

// The nearest observed range per angular cell of the camera's view.
class ViewCells {
 public:
  ViewCells(const std::vector<Eigen::Vector3d>& points_W, const Eigen::Vector3d& camera_W,
            double cell_rad)
      : camera_(camera_W), cell_(cell_rad) {
    for (const auto& p : points_W) {
      const auto [key, range] = Key(p);
      auto [it, added] = nearest_.emplace(key, range);
      if (!added) it->second = std::min(it->second, range);
    }
  }

  // Whether the camera would have seen `p`: in front of the surface it saw along that ray (by
  // more than `tolerance_m`), or where it saw past the object (no observed point in the cell or
  // its eight neighbours).
  bool Seen(const Eigen::Vector3d& p, double tolerance_m) const {
    const auto [key, range] = Key(p);
    const auto [u, v] = Unpack(key);
    double nearest = std::numeric_limits<double>::infinity();
    for (int du = -1; du <= 1; ++du) {
      for (int dv = -1; dv <= 1; ++dv) {
        const auto it = nearest_.find(Pack(u + du, v + dv));
        if (it != nearest_.end()) nearest = std::min(nearest, it->second);
      }
    }
    return !std::isfinite(nearest) || range < nearest - tolerance_m;
  }

 private:
  static std::int64_t Pack(std::int64_t u, std::int64_t v) { return (u << 32) ^ (v & 0xffffffff); }
  static std::pair<std::int64_t, std::int64_t> Unpack(std::int64_t key) {
    return {key >> 32, static_cast<std::int32_t>(key & 0xffffffff)};
  }
  std::pair<std::int64_t, double> Key(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - camera_;
    const double azimuth = std::atan2(d.y(), d.x());
    const double elevation = std::atan2(d.z(), d.head<2>().norm());
    return {Pack(static_cast<std::int64_t>(std::floor(azimuth / cell_)),
                 static_cast<std::int64_t>(std::floor(elevation / cell_))),
            d.norm()};
  }

  Eigen::Vector3d camera_;
  double cell_;
  std::unordered_map<std::int64_t, double> nearest_;
};

// The share of `surface` the camera would have seen, counting points inside the table too; the
// band just above the table is not held against the view.
double Violations(const std::vector<Eigen::Vector3d>& surface, const ViewCells& view,
                  double table_height_m, const ShapeCompletionParams& p) {
  if (surface.empty()) return 1.0;
  int seen = 0;
  for (const auto& s : surface) {
    if (s.z() < table_height_m - p.view_tolerance_m) {
      ++seen;  // inside the table
    } else if (s.z() > table_height_m + p.table_band_m) {
      seen += view.Seen(s, p.view_tolerance_m);
    }
  }
  return static_cast<double>(seen) / surface.size();
}

// ---- Superquadric (eq. 1, 2) -------------------------------------------------------------------

// x = [a, b, c, e1, e2, tx, ty, tz, roll, pitch, yaw].
Superquadric FromParameters(const Eigen::VectorXd& x) {
  Superquadric q;
  q.scale_m = x.head<3>().cwiseAbs().cwiseMax(1e-3);
  q.e1 = std::clamp(x[3], 0.1, 1.9);
  q.e2 = std::clamp(x[4], 0.1, 1.9);
  q.X_WS = Eigen::Isometry3d::Identity();
  q.X_WS.translation() = x.segment<3>(5);
  q.X_WS.linear() = (Eigen::AngleAxisd(x[10], Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(x[9], Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(x[8], Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  return q;
}

// The residuals of eq. 2, sqrt(abc) (F^e1 - 1) per point, and one that keeps the superquadric's
// lowest point on the table (the object stands there).
struct SuperquadricCost {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

  const std::vector<Eigen::Vector3d>* points;
  double table_height_m;
  double max_scale_m;         // no half-extent beyond the points' footprint diagonal
  Eigen::Vector2d footprint;  // the points' half-extents across the table, as seen
  double compact;             // how strongly the footprint stays as seen (0: free)

  int inputs() const { return 11; }
  int values() const { return static_cast<int>(points->size()) + 3; }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    Superquadric q = FromParameters(x);
    q.scale_m = q.scale_m.cwiseMin(max_scale_m);
    const double scale = std::sqrt(q.scale_m.prod());
    const Eigen::Isometry3d X_SW = q.X_WS.inverse();
    for (std::size_t i = 0; i < points->size(); ++i) {
      r[i] = scale * (std::pow(InsideOutsideInFrame(q, X_SW * (*points)[i]), q.e1) - 1.0);
    }
    const Eigen::Matrix3d R = q.X_WS.linear();
    const double bottom = q.X_WS.translation().z() - R.row(2).cwiseAbs().dot(q.scale_m);
    const double n = std::sqrt(static_cast<double>(points->size()));
    r[points->size()] = n * (bottom - table_height_m);
    for (int k = 0; k < 2; ++k)
      r[points->size() + 1 + k] = n * compact * (q.scale_m[k] - footprint[k]);
    return 0;
  }
};

// The radial distance from `p` to the superquadric's surface (Jaklic et al.).
double RadialDistance(const Superquadric& q, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_S = q.X_WS.inverse() * p_W;
  const double f = InsideOutsideInFrame(q, p_S);
  const double r = p_S.norm();
  return r * std::abs(1.0 - std::pow(std::max(f, 1e-12), -q.e1 / 2.0));
}

// The cloud mirrored about the vertical plane whose normal is the horizontal view direction,
// placed half the object's visible width behind its front: the symmetry plane of an object about
// as deep as it is wide (Bohg et al.'s plane, with the depth prior in place of their search).
std::vector<Eigen::Vector3d> Mirrored(const std::vector<Eigen::Vector3d>& points_W,
                                      const Eigen::Vector3d& camera_W) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points_W) centroid += p;
  centroid /= static_cast<double>(points_W.size());
  Eigen::Vector3d u = centroid - camera_W;
  u.z() = 0;
  if (u.norm() < 1e-9) return points_W;
  u.normalize();
  const Eigen::Vector3d v(-u.y(), u.x(), 0);
  double front = std::numeric_limits<double>::infinity();
  double lo = front, hi = -front;
  for (const auto& p : points_W) {
    front = std::min(front, p.dot(u));
    lo = std::min(lo, p.dot(v));
    hi = std::max(hi, p.dot(v));
  }
  const double plane = front + 0.5 * (hi - lo);
  // Each point and its mirror image, every other point of the cloud: as many as the plain fit.
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < points_W.size(); i += 2) {
    out.push_back(points_W[i]);
    out.push_back(points_W[i] - 2.0 * (points_W[i].dot(u) - plane) * u);
  }
  return out;
}

// ---- Rotational extrusion (eq. 3) --------------------------------------------------------------

// Unit normals of `points_W` (PCL, from their 12 nearest neighbours), facing the camera.
std::vector<Eigen::Vector3d> Normals(const std::vector<Eigen::Vector3d>& points_W,
                                     const Eigen::Vector3d& camera_W) {
  internal::QuietPcl();
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : points_W) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimate;
  estimate.setInputCloud(cloud);
  estimate.setKSearch(std::min<int>(12, static_cast<int>(points_W.size()) - 1));
  estimate.setViewPoint(camera_W.x(), camera_W.y(), camera_W.z());
  pcl::PointCloud<pcl::Normal> normals;
  estimate.compute(normals);
  std::vector<Eigen::Vector3d> out;
  out.reserve(points_W.size());
  for (const auto& n : normals) {
    const Eigen::Vector3d v(n.normal_x, n.normal_y, n.normal_z);
    out.push_back(v.allFinite() ? v : Eigen::Vector3d::Zero());
  }
  return out;
}

struct Axis {
  Eigen::Vector2d xy{0, 0};    // where it meets the table
  Eigen::Vector2d tilt{0, 0};  // its x and y slopes per metre of height
  Eigen::Vector3d Direction() const { return Eigen::Vector3d(tilt.x(), tilt.y(), 1).normalized(); }
};

// The axis' first guess: the median of where pairs of horizontal normal lines cross.
Eigen::Vector2d AxisFromNormalPairs(const std::vector<Eigen::Vector3d>& points_W,
                                    const std::vector<Eigen::Vector3d>& normals, int pairs,
                                    Rng* rng) {
  std::vector<int> usable;
  for (std::size_t i = 0; i < normals.size(); ++i) {
    if (normals[i].head<2>().norm() > 0.5) usable.push_back(static_cast<int>(i));
  }
  std::vector<double> xs, ys;
  if (usable.size() >= 2) {
    const int last = static_cast<int>(usable.size()) - 1;
    for (int k = 0; k < pairs; ++k) {
      const int i = usable[rng->UniformInt(0, last)], j = usable[rng->UniformInt(0, last)];
      const Eigen::Vector2d p = points_W[i].head<2>(), q = points_W[j].head<2>();
      const Eigen::Vector2d n = normals[i].head<2>().normalized();
      const Eigen::Vector2d m = normals[j].head<2>().normalized();
      const double cross = n.x() * m.y() - n.y() * m.x();
      if (std::abs(cross) < 0.2) continue;  // near-parallel lines cross far off
      const Eigen::Vector2d d = q - p;
      const double s = (d.x() * m.y() - d.y() * m.x()) / cross;
      if (s > 0) continue;  // the axis lies behind the surface, against the normal
      const Eigen::Vector2d c = p + s * n;
      xs.push_back(c.x());
      ys.push_back(c.y());
    }
  }
  if (xs.empty()) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : points_W) mean += p.head<2>();
    return mean / static_cast<double>(points_W.size());
  }
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  return Eigen::Vector2d(median(xs), median(ys));
}

// Height along the axis and distance from it.
Eigen::Vector2d HeightRadius(const Axis& axis, double table_height_m, const Eigen::Vector3d& p) {
  const Eigen::Vector3d o(axis.xy.x(), axis.xy.y(), table_height_m);
  const Eigen::Vector3d a = axis.Direction();
  const double h = (p - o).dot(a);
  return Eigen::Vector2d(h, (p - o - h * a).norm());
}

// The bounds of the (height, radius) grid of eq. 3, fixed once so that energies compare.
struct ProfileGrid {
  double h_max{0}, r_max{0};
  int cells{20};
};

// The density energy of eq. 3: the mean difference of a cell's count to its neighbours' over the
// points rotated onto one (height, radius) plane; large when they trace one sharp profile.
double ProfileEnergy(const Axis& axis, const std::vector<Eigen::Vector3d>& points_W,
                     double table_height_m, const ProfileGrid& grid) {
  const int n = grid.cells;
  std::vector<int> count(n * n, 0);
  for (const auto& p : points_W) {
    const Eigen::Vector2d hr = HeightRadius(axis, table_height_m, p);
    const int i = std::clamp(static_cast<int>(hr.x() / grid.h_max * n), 0, n - 1);
    const int j = std::clamp(static_cast<int>(hr.y() / grid.r_max * n), 0, n - 1);
    ++count[i * n + j];
  }
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{0, 1}}) {
        if (i + di < n && j + dj < n)
          sum += std::abs(count[i * n + j] - count[(i + di) * n + j + dj]);
      }
    }
  }
  return sum / (static_cast<double>(n * n) * points_W.size());
}

// The profile: per height bin, the median radius of the points on the sides (normals across
// the axis); the caps' points (normals along it) only set the height.
RotationalExtrusion ProfileOf(const Axis& axis, const std::vector<Eigen::Vector3d>& points_W,
                              const std::vector<Eigen::Vector3d>& normals, double table_height_m,
                              double bin_m) {
  RotationalExtrusion e;
  e.axis_point_W = Eigen::Vector3d(axis.xy.x(), axis.xy.y(), table_height_m);
  e.axis_W = axis.Direction();
  e.bin_m = bin_m;
  std::vector<Eigen::Vector2d> hr(points_W.size());
  double top = 0;
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    hr[i] = HeightRadius(axis, table_height_m, points_W[i]);
    top = std::max(top, hr[i].x());
  }
  e.height_m = top;
  std::vector<std::vector<double>> radii(
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(top / bin_m))));
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    if (hr[i].x() < 0 || std::abs(normals[i].dot(e.axis_W)) > 0.7) continue;
    const auto bin = std::min(static_cast<std::size_t>(hr[i].x() / bin_m), radii.size() - 1);
    radii[bin].push_back(hr[i].y());
  }
  e.radius_m.assign(radii.size(), -1.0);
  for (std::size_t b = 0; b < radii.size(); ++b) {
    auto& r = radii[b];
    if (r.empty()) continue;
    std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
    e.radius_m[b] = r[r.size() / 2];
  }
  // Bins the view missed (the bottom hidden by the table edge, say) take the nearest seen one's.
  for (std::size_t b = 0; b < e.radius_m.size(); ++b) {
    if (e.radius_m[b] >= 0) continue;
    for (std::size_t d = 1; d < e.radius_m.size(); ++d) {
      if (b + d < e.radius_m.size() && e.radius_m[b + d] >= 0) {
        e.radius_m[b] = e.radius_m[b + d];
        break;
      }
      if (b >= d && e.radius_m[b - d] >= 0) {
        e.radius_m[b] = e.radius_m[b - d];
        break;
      }
    }
  }
  return e;
}

double ProfileRadius(const RotationalExtrusion& e, double h) {
  if (e.radius_m.empty()) return 0;
  const double x = std::clamp(h / e.bin_m - 0.5, 0.0, e.radius_m.size() - 1.0);
  const auto b = static_cast<std::size_t>(x);
  const double f = x - b;
  const double r0 = std::max(e.radius_m[b], 0.0);
  const double r1 = std::max(e.radius_m[std::min(b + 1, e.radius_m.size() - 1)], 0.0);
  return (1 - f) * r0 + f * r1;
}

// The distance from `p` to the closed surface: the revolved profile and its two caps.
double ProfileDistance(const RotationalExtrusion& e, const Axis& axis, double table_height_m,
                       const Eigen::Vector3d& p) {
  const double top = e.height_m;
  const Eigen::Vector2d hr = HeightRadius(axis, table_height_m, p);
  const double h = hr.x(), r = hr.y();
  const double side = std::hypot(r - ProfileRadius(e, h), std::max({0.0, -h, h - top}));
  const auto cap = [&](double at) {
    return std::hypot(h - at, std::max(0.0, r - ProfileRadius(e, at)));
  };
  return std::min({side, cap(0.0), cap(top)});
}

CompletedShape Rotational(const std::vector<Eigen::Vector3d>& points_W,
                          const std::vector<Eigen::Vector3d>& normals, double table_height_m,
                          const ShapeCompletionParams& p, Rng* rng) {
  Axis axis;
  axis.xy = AxisFromNormalPairs(points_W, normals, p.axis_pairs, rng);
  ProfileGrid grid;
  for (const auto& q : points_W) {
    const Eigen::Vector2d hr = HeightRadius(axis, table_height_m, q);
    grid.h_max = std::max(grid.h_max, hr.x());
    grid.r_max = std::max(grid.r_max, hr.y());
  }
  // 5 to 30 cells a side, as the thesis' grids, by how many points fill them.
  grid.cells = std::clamp(static_cast<int>(std::sqrt(points_W.size()) / 3), 5, 30);
  grid.h_max = std::max(grid.h_max * 1.2, 1e-3);
  grid.r_max = std::max(grid.r_max * 1.5, 1e-3);
  // Pattern search over the axis' foot and tilt for the sharpest profile.
  double energy = ProfileEnergy(axis, points_W, table_height_m, grid);
  double step_xy = 0.01, step_tilt = 0.05;
  for (int k = 0; k < p.axis_refine_steps && step_xy > 1e-4; ++k) {
    bool better = false;
    for (int c = 0; c < 4; ++c) {
      for (const double sign : {1.0, -1.0}) {
        Axis trial = axis;
        if (c < 2)
          trial.xy[c] += sign * step_xy;
        else
          trial.tilt[c - 2] += sign * step_tilt;
        const double e = ProfileEnergy(trial, points_W, table_height_m, grid);
        if (e > energy + 1e-12) energy = e, axis = trial, better = true;
      }
    }
    if (!better) step_xy *= 0.5, step_tilt *= 0.5;
  }
  CompletedShape s;
  s.method = CompletionMethod::kRotational;
  s.rotational = ProfileOf(axis, points_W, normals, table_height_m, p.profile_bin_m);
  s.points_W = s.rotational->SurfacePoints(2 * p.surface_samples);
  return s;
}

CompletedShape FromSuperquadric(CompletionMethod method, const Superquadric& q,
                                const ShapeCompletionParams& p) {
  CompletedShape s;
  s.method = method;
  s.superquadric = q;
  s.points_W = q.SurfacePoints(p.surface_samples);
  return s;
}

}  // namespace

double SurfaceDistance(const CompletedShape& s, const Eigen::Vector3d& p_W) {
  if (s.superquadric) return RadialDistance(*s.superquadric, p_W);
  if (!s.rotational) return std::numeric_limits<double>::infinity();
  const RotationalExtrusion& e = *s.rotational;
  Axis axis;
  axis.xy = e.axis_point_W.head<2>();
  axis.tilt = e.axis_W.head<2>() / e.axis_W.z();
  return ProfileDistance(e, axis, e.axis_point_W.z(), p_W);
}

const char* CompletionMethodName(CompletionMethod method) {
  switch (method) {
    case CompletionMethod::kSymmetrySuperquadric:
      return "symmetry_superquadric";
    case CompletionMethod::kSuperquadric:
      return "superquadric";
    case CompletionMethod::kCompactSuperquadric:
      return "compact_superquadric";
    case CompletionMethod::kRotational:
      return "rotational";
  }
  return "?";
}

double Superquadric::InsideOutside(const Eigen::Vector3d& p_W) const {
  return InsideOutsideInFrame(*this, X_WS.inverse() * p_W);
}

std::vector<Eigen::Vector3d> Superquadric::SurfacePoints(int n) const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(n + 1) * 2 * n);
  for (int i = 0; i <= n; ++i) {
    const double eta = -M_PI / 2 + M_PI * i / n;
    for (int j = 0; j < 2 * n; ++j) {
      const double omega = -M_PI + M_PI * j / n;
      const double ce = SignedPow(std::cos(eta), e1);
      const Eigen::Vector3d s(scale_m.x() * ce * SignedPow(std::cos(omega), e2),
                              scale_m.y() * ce * SignedPow(std::sin(omega), e2),
                              scale_m.z() * SignedPow(std::sin(eta), e1));
      out.push_back(X_WS * s);
    }
  }
  return out;
}

std::vector<Eigen::Vector3d> RotationalExtrusion::SurfacePoints(int per_turn) const {
  const Eigen::Vector3d a = axis_W.normalized();
  const Eigen::Vector3d u = a.unitOrthogonal(), v = a.cross(u);
  std::vector<Eigen::Vector3d> out;
  const auto ring = [&](double h, double r) {
    for (int k = 0; k < per_turn; ++k) {
      const double t = 2 * M_PI * k / per_turn;
      out.push_back(axis_point_W + h * a + r * (std::cos(t) * u + std::sin(t) * v));
    }
  };
  for (std::size_t b = 0; b < radius_m.size(); ++b) {
    ring(std::min((b + 0.5) * bin_m, height_m), std::max(radius_m[b], 0.0));
  }
  // The caps: rings shrinking to the axis at the bottom and the top.
  if (!radius_m.empty()) {
    const double step = 2 * M_PI / per_turn * std::max(radius_m.front(), radius_m.back());
    for (const auto& [h, r0] : {std::pair{0.0, std::max(radius_m.front(), 0.0)},
                                std::pair{height_m, std::max(radius_m.back(), 0.0)}}) {
      for (double r = r0 - step; r > 0; r -= std::max(step, 1e-3)) ring(h, r);
    }
  }
  return out;
}

Superquadric FitSuperquadric(const std::vector<Eigen::Vector3d>& points_W, double table_height_m,
                             int iterations, double compact) {
  // The first guess: an upright ellipsoid filling the points' box, yawed along their spread.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  double top = table_height_m;
  for (const auto& p : points_W) mean += p.head<2>(), top = std::max(top, p.z());
  mean /= static_cast<double>(points_W.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points_W) cov += (p.head<2>() - mean) * (p.head<2>() - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d major = eig.eigenvectors().col(1);
  const double yaw = std::atan2(major.y(), major.x());
  const Eigen::Vector2d minor(-major.y(), major.x());
  double lo_a = 1e9, hi_a = -1e9, lo_b = 1e9, hi_b = -1e9;
  for (const auto& p : points_W) {
    const Eigen::Vector2d d = p.head<2>() - mean;
    lo_a = std::min(lo_a, d.dot(major)), hi_a = std::max(hi_a, d.dot(major));
    lo_b = std::min(lo_b, d.dot(minor)), hi_b = std::max(hi_b, d.dot(minor));
  }
  const Eigen::Vector2d centre = mean + 0.5 * (lo_a + hi_a) * major + 0.5 * (lo_b + hi_b) * minor;
  const double half_height = std::max(0.5 * (top - table_height_m), 0.005);
  Eigen::VectorXd x(11);
  x << std::max(0.5 * (hi_a - lo_a), 0.005), std::max(0.5 * (hi_b - lo_b), 0.005), half_height, 1.0,
      1.0, centre.x(), centre.y(), table_height_m + half_height, 0.0, 0.0, yaw;
  const double max_scale = std::max(std::hypot(hi_a - lo_a, hi_b - lo_b), top - table_height_m);
  SuperquadricCost cost{&points_W, table_height_m, max_scale, x.head<2>(), compact};
  Eigen::NumericalDiff<SuperquadricCost> diff(cost);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<SuperquadricCost>> lm(diff);
  lm.parameters.maxfev = iterations * 12;
  lm.minimize(x);
  Superquadric q = FromParameters(x);
  q.scale_m = q.scale_m.cwiseMin(max_scale);
  return q;
}

std::vector<CompletedShape> CompleteShape(const std::vector<Eigen::Vector3d>& all_points_W,
                                          double table_height_m, const Eigen::Vector3d& camera_W,
                                          const ShapeCompletionParams& p, Rng* rng) {
  if (all_points_W.size() < 10) return {};
  // The fits on every k-th point; the residuals on all of them.
  const std::size_t stride =
      (all_points_W.size() + p.max_fit_points - 1) / static_cast<std::size_t>(p.max_fit_points);
  const std::vector<Eigen::Vector3d> all_normals = Normals(all_points_W, camera_W);
  std::vector<Eigen::Vector3d> points_W;
  for (std::size_t i = 0; i < all_points_W.size(); i += stride) points_W.push_back(all_points_W[i]);
  std::vector<CompletedShape> shapes;
  shapes.push_back(FromSuperquadric(
      CompletionMethod::kSymmetrySuperquadric,
      FitSuperquadric(Mirrored(points_W, camera_W), table_height_m, p.superquadric_iterations, 0.0),
      p));
  shapes.push_back(FromSuperquadric(
      CompletionMethod::kSuperquadric,
      FitSuperquadric(points_W, table_height_m, p.superquadric_iterations, 0.0), p));
  shapes.push_back(FromSuperquadric(
      CompletionMethod::kCompactSuperquadric,
      FitSuperquadric(points_W, table_height_m, p.superquadric_iterations, 1.0), p));
  // The energy of eq. 3 needs the density of every point (on a few hundred it drifts); it is
  // linear in them.
  shapes.push_back(Rotational(all_points_W, all_normals, table_height_m, p, rng));
  const ViewCells view(all_points_W, camera_W, p.view_cell_rad);
  for (auto& s : shapes) {
    double sum = 0;
    for (const auto& q : all_points_W) sum += SurfaceDistance(s, q);
    s.surface_error_m = sum / all_points_W.size();
    s.violations = Violations(s.points_W, view, table_height_m, p);
    s.residual_m = s.surface_error_m + p.violation_weight_m * s.violations;
  }
  std::stable_sort(shapes.begin(), shapes.end(),
                   [](const auto& a, const auto& b) { return a.residual_m < b.residual_m; });
  return shapes;
}

}  // namespace seekbench::perception
