#pragma once
/// `seekbench bench completion`: shape completion (perception/shape_completion.h) measured
/// against the catalog's true surfaces. Each catalog model is instanced (seeded) on a table and
/// seen by the head camera from seeded poses around it with depth noise on, as the recognizer's
/// training stages it; the agent's own segmentation gives the object's cluster, the completion
/// runs on it, and the completed surface is compared with the instance's visual mesh where the
/// simulator holds it.

#include <functional>
#include <string>
#include <vector>

#include "perception/inspect.h"
#include "perception/shape_completion.h"

namespace seekbench::eval {

struct CompletionEvalParams {
  int instances_per_category{2};
  int views_per_instance{3};
  int camera_width{640}, camera_height{480};
  double min_distance_m{0.6}, max_distance_m{1.2};  // camera to object, horizontally
  unsigned long long seed{2024};
  /// A true surface vertex this near the completed surface is covered.
  double coverage_within_m{0.005};
  std::vector<std::string> categories;  // empty: the whole catalog
  bool keep_points{false};              // CompletionSample's points, for a picture
  perception::InspectParams inspect;
  perception::ShapeCompletionParams completion;
};

/// One completed view.
struct CompletionSample {
  std::string category;
  bool rotational{false};  // the model's largest part is round about the vertical
  double diameter_m{0};    // the instance's larger footprint side
  std::string method;      // the chosen completion's
  double error_m{0};       // mean distance from the completed points to the true surface
  double coverage{0};      // share of the true surface's vertices near the completed surface
  double ms{0};            // CompleteShape's wall time
  int points{0};           // in the object's cluster
  /// For the first view of each category when CompletionEvalParams::keep_points: the camera,
  /// the cluster, the chosen completion's points and the true mesh's vertices, in W.
  Eigen::Vector3d camera_W{0, 0, 0};
  std::vector<Eigen::Vector3d> observed, completed, truth;
};

struct CompletionEvaluation {
  std::vector<CompletionSample> samples;
  int views{0};        // rendered
  int unsegmented{0};  // views whose object no cluster held
};

/// @param progress called after each category with (done, total, name).
CompletionEvaluation EvaluateCompletion(
    const CompletionEvalParams& params,
    const std::function<void(int, int, const std::string&)>& progress = {});

}  // namespace seekbench::eval
