#pragma once
/// Cognitive attention (thesis ch. 4 sec. 3.1): from what the robot knows of a table and
/// where its camera is, decide whether the table is in view (most of its contour inside the
/// image, close enough) and which image region holds it and what stands on it, so later
/// stages process only that region.

#include <Eigen/Geometry>

#include "core/types.h"
#include "perception/tabletop.h"

namespace seekbench::perception {

struct AttentionParams {
  double min_contour_fraction{0.8};  // of the top's contour inside the image
  double max_distance_m{2.0};        // camera to the centre of the top
  double max_object_height_m{0.45};  // the region reaches this far above the top
  int contour_samples{64};
  int margin_px{6};

  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
  /// Every tunable with its range (core/params.h).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("min_contour_fraction", &min_contour_fraction, 0.0, 1.0);
    a->Visit("max_distance_m", &max_distance_m, 0.0, 20.0);
    a->Visit("max_object_height_m", &max_object_height_m, 0.0, 4.5);
    a->Visit("contour_samples", &contour_samples, 1, 640);
    a->Visit("margin_px", &margin_px, 1, 60);
  }
};

struct Attention {
  bool in_view{false};  // both conditions hold
  double contour_fraction{0};
  double distance_m{0};
  /// The image region of the top and the prism above it (clipped to the image); empty when
  /// no part of it is in front of the camera and inside the image.
  PixelRect roi;
};

/// @param X_WC the optical frame in the world (+z forward, +x right, +y down).
Attention AttendTable(const TableRegion& table, const CameraIntrinsics& K,
                      const Eigen::Isometry3d& X_WC, const AttentionParams& params);

}  // namespace seekbench::perception
