#pragma once
/// Recognition by simple features (size and colour) against the robot's object models: each
/// label scores by a Gaussian likelihood of the measured size under its model and of the
/// measured colour around the nearest of its training samples.

#include <string>
#include <utility>
#include <vector>

#include "perception/object_models.h"
#include "perception/tabletop.h"

namespace seekbench::perception {

struct RecognizerParams {
  double min_extent_sigma_m{0.012};  // floor on the model spread (noise, partial views)
  double relative_extent_sigma{0.08};
  double min_rgb_sigma{0.05};
  double sample_rgb_sigma{0.06};  // colour bandwidth around each training sample
  double color_weight{1.0};
  int top_k{3};
  /// A candidate further than this many model sigmas from its best model in any feature is
  /// "unknown" (segmentation fragments, objects the robot has no model for).
  double max_feature_sigma{5.0};
};

inline constexpr const char* kUnknownLabel = "unknown";

struct Recognition {
  std::string label;     // best label, or kUnknownLabel
  double confidence{0};  // posterior of the best label among the models, in [0, 1]
  double log_likelihood{0};
  std::vector<std::pair<std::string, double>> top_k;  // (label, posterior), best first
};

/// @throws std::invalid_argument if the database is empty.
Recognition Recognize(const ObjectFeatures& measured, const ObjectModelDb& db,
                      const RecognizerParams& params);

inline ObjectFeatures FeaturesOf(const ObjectCandidate& c) { return {c.extent_m, c.mean_rgb}; }

}  // namespace seekbench::perception
