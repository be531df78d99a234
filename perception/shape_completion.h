#pragma once
/// Shape completion (thesis ch. 6): the closed shape of an object from the partial cloud one
/// depth view gives of it, standing on a table. Each method proposes a closed shape; the one
/// that explains the view best is chosen:
///   superquadric   an 11-parameter superquadric (eq. 1) fitted by Levenberg-Marquardt on the
///                  radial cost of eq. 2, to the cloud mirrored about its symmetry plane (the
///                  thesis' preprocessing, after Bohg et al.), to the plain cloud, and to
///                  the plain cloud with its footprint held near the one seen (compact: the
///                  least depth the camera did not see);
///   rotational     an axis of rotational extrusion from pairs of normals, refined on the
///                  density energy of eq. 3, and the profile it reveals revolved around it.
/// "Best" is the fit residual: the mean distance from the observed points to the completed
/// surface plus a penalty for completed points the camera would have seen (in front of what it
/// saw, or where it saw past the object). Input is perception's own: points, the table height
/// and the camera position; no simulator data.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/params.h"
#include "core/rng.h"

namespace seekbench::perception {

enum class CompletionMethod {
  kSymmetrySuperquadric,
  kSuperquadric,
  kCompactSuperquadric,
  kRotational
};
/// "symmetry_superquadric", "superquadric", "compact_superquadric", "rotational".
const char* CompletionMethodName(CompletionMethod method);

/// A superquadric in its frame S (eq. 1): half-extents a, b, c along x, y, z; e1 shapes the
/// cross-section through z, e2 the one parallel to xy (1, 1: an ellipsoid; near 0: a box).
/// With its pose, 11 parameters.
struct Superquadric {
  Eigen::Vector3d scale_m{0.05, 0.05, 0.05};
  double e1{1.0}, e2{1.0};
  Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};

  /// The inside-outside function F of eq. 1 at `p_W`: < 1 inside, 1 on the surface.
  double InsideOutside(const Eigen::Vector3d& p_W) const;
  /// Points on the surface in W, from an n x 2n grid of its parametric angles.
  std::vector<Eigen::Vector3d> SurfacePoints(int n) const;
};

/// A rotational extrusion: the profile, radius against height along the axis, revolved.
struct RotationalExtrusion {
  Eigen::Vector3d axis_point_W{0, 0, 0};  // where the axis meets the table plane
  Eigen::Vector3d axis_W{0, 0, 1};        // unit, pointing up
  double height_m{0};                     // from the table to the top cap, along the axis
  double bin_m{0.005};                    // height of a profile bin
  std::vector<double> radius_m;           // per bin from the table up

  /// Points on the surface (and the top and bottom caps) in W, `per_turn` around the axis.
  std::vector<Eigen::Vector3d> SurfacePoints(int per_turn) const;
};

struct ShapeCompletionParams {
  /// Angular size of a cell of the camera's view, for the visibility penalty (rad; about 3
  /// pixels of a 640-wide Kinect).
  double view_cell_rad{0.005};
  /// A completed point this much in front of the seen surface along its ray is a violation.
  double view_tolerance_m{0.01};
  /// Completed points this near the table are not held against the view: segmentation keeps
  /// no points there (tabletop's above_plane_m) and the table edge hides the rest.
  double table_band_m{0.02};
  /// The residual's price of completed points the camera would have seen: this many metres
  /// for all of them.
  double violation_weight_m{0.05};
  int superquadric_iterations{100};
  int max_fit_points{200};      // the fits use every k-th point, at most this many
  int axis_pairs{400};          // normal pairs sampled for the rotational axis
  int axis_refine_steps{40};    // pattern-search steps on the energy of eq. 3
  double profile_bin_m{0.005};  // the rotational profile's height bins
  int surface_samples{24};      // per parametric direction (superquadric) or turn (rotational)

  template <class V>
  void Visit(V* v) {
    v->Visit("view_cell_rad", &view_cell_rad, 1e-4, 0.1);
    v->Visit("view_tolerance_m", &view_tolerance_m, 0.0, 0.2);
    v->Visit("table_band_m", &table_band_m, 0.0, 0.2);
    v->Visit("violation_weight_m", &violation_weight_m, 0.0, 1.0);
    v->Visit("superquadric_iterations", &superquadric_iterations, 1, 10000);
    v->Visit("max_fit_points", &max_fit_points, 20, 1000000);
    v->Visit("axis_pairs", &axis_pairs, 10, 100000);
    v->Visit("axis_refine_steps", &axis_refine_steps, 0, 10000);
    v->Visit("profile_bin_m", &profile_bin_m, 1e-3, 0.1);
    v->Visit("surface_samples", &surface_samples, 4, 512);
  }
};

/// One method's closed shape.
struct CompletedShape {
  CompletionMethod method{CompletionMethod::kSuperquadric};
  std::vector<Eigen::Vector3d> points_W;  // the closed surface, sampled
  std::optional<Superquadric> superquadric;
  std::optional<RotationalExtrusion> rotational;
  double surface_error_m{0};  // mean distance from the observed points to points_W
  double violations{0};       // share of points_W the camera would have seen
  double residual_m{0};       // surface_error_m + violation_weight_m * violations
};

/// Completes the partial cloud `points_W` of one object standing on the plane z =
/// `table_height_m`, seen from `camera_W`, by every method; best (least residual) first.
/// Fewer than 10 points give nothing. The rotational axis' normal pairs are drawn from `rng`.
std::vector<CompletedShape> CompleteShape(const std::vector<Eigen::Vector3d>& points_W,
                                          double table_height_m, const Eigen::Vector3d& camera_W,
                                          const ShapeCompletionParams& params, Rng* rng);

/// The distance from `p_W` to `shape`'s surface: radial for a superquadric (Jaklic et al.), to
/// the revolved profile and its caps for a rotational extrusion.
double SurfaceDistance(const CompletedShape& shape, const Eigen::Vector3d& p_W);

/// The superquadric of least radial cost (eq. 2) for `points_W`, from an upright box guess on
/// the table. `compact` > 0 holds its footprint near the points' (a residual of that weight per
/// metre, times the root of the point count); exposed for tests and the bench.
Superquadric FitSuperquadric(const std::vector<Eigen::Vector3d>& points_W, double table_height_m,
                             int iterations, double compact = 0.0);

}  // namespace seekbench::perception
