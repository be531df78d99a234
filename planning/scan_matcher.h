#pragma once
/// Localization against the prior map (issue 4): a base-laser scan, placed at a guessed pose,
/// is matched point-to-line to the map's walls and furniture outlines (iterated, reweighted
/// least squares over x, y, yaw), correcting odometry drift. Pure function over plain values.

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "core/types.h"
#include "planning/prior_map.h"

namespace seekbench::planning {

using Segment2 = std::pair<Eigen::Vector2d, Eigen::Vector2d>;

/// What a horizontal laser at base height sees of the map: both faces of every wall and the
/// outline of every piece of non-container furniture (tables stand on legs and are left out).
std::vector<Segment2> LaserMapSegments(const PriorMap& map);

struct ScanMatchParams {
  int stride{2};                     // use every stride-th beam
  double max_correspondence_m{0.3};  // beyond this from any segment a point is an outlier
  double huber_m{0.03};              // residuals beyond this count linearly
  int iterations{10};
  int min_inliers{40};
  double max_rms_m{0.04};  // accept the match only if it fits this well
  /// Every tunable with its range (core/params.h).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("stride", &stride, 1, 16);
    a->Visit("max_correspondence_m", &max_correspondence_m, 0.001, 3.0);
    a->Visit("huber_m", &huber_m, 0.001, 1.0);
    a->Visit("iterations", &iterations, 1, 100);
    a->Visit("min_inliers", &min_inliers, 1, 400);
    a->Visit("max_rms_m", &max_rms_m, 0.001, 1.0);
  }
};

struct ScanMatchResult {
  bool ok{false};
  Pose2 pose;  // the corrected base pose (the guess when !ok)
  int inliers{0};
  double rms_m{0};
  std::string reason;  // why not ok
};

/// `X_BL`: the laser in the base frame. @throws std::invalid_argument if `segments` is empty.
ScanMatchResult MatchScan(const LaserScan& scan, const Eigen::Isometry3d& X_BL, const Pose2& guess,
                          const std::vector<Segment2>& segments, const ScanMatchParams& params);

}  // namespace seekbench::planning
