#pragma once
/// What recognition measures on one segmented object candidate: geometry (the Viewpoint
/// Feature Histogram of its points, Rusu et al. 2010, and its metric extents) and appearance
/// (colour histogram and HOG of its image crop, masked to its pixels).

#include <Eigen/Core>
#include <vector>

#include "core/types.h"
#include "perception/tabletop.h"

namespace seekbench::perception {

inline constexpr int kVfhBins = 308;

struct FeatureParams {
  double normal_radius_m{0.015};  // normals for the VFH
  double voxel_m{0.004};          // downsampling of the cluster before the VFH
  int crop_px{48};                // the crop is resized to crop_px x crop_px for the HOG
  /// The geometric descriptor the kd-tree indexes is the VFH and the log extents, each scaled
  /// by its median same-label nearest distance, the extents weighted by this.
  double extent_weight{0.5};
};

struct ObjectFeatures {
  std::vector<float> vfh;             // kVfhBins, or empty when the cluster had too few points
  Eigen::Vector3d extent_m{0, 0, 0};  // footprint major, minor, height
  std::vector<float> appearance;      // colour histogram then HOG; empty without an image
};

/// @param cloud_W the cloud the candidate was segmented from (indices and pixels refer to it).
/// @param viewpoint_W the camera position.
/// @param rgb the image the cloud came from (may be empty: no appearance features).
ObjectFeatures ComputeFeatures(const PointCloud& cloud_W, const ObjectCandidate& candidate,
                               const Eigen::Vector3d& viewpoint_W, const RgbImage& rgb,
                               const FeatureParams& params);

/// The length of the appearance vector for these parameters: the colour histogram's
/// kColourBins, then the HOG.
int AppearanceLength(const FeatureParams& params);
inline constexpr int kColourBins = 12 * 4 + 4;  // hue x saturation, then grey levels

}  // namespace seekbench::perception
