#pragma once
/// Recognition of segmented object candidates, trained offline on rendered views of catalog
/// objects alone and of objects among neighbours in training-seed homes (`seekbench train
/// recognizer`), and loaded here as plain data (DESIGN.md, agent boundary). Two cues, each a
/// random forest (OpenCV ml::RTrees) whose votes give a log score per label:
/// - geometry: the view's VFH, its metric extents and the HOG of its masked crop (the 3D shape
///   and the outline). Without an image crop, the VFH and the extents are matched with a FLANN
///   kd-tree against the views of the database instead (thesis ch. 8 sec. V-B); the kd-tree
///   also tells unknown candidates (far from every view) in either case;
/// - appearance: the crop's colour histogram with the extents.
/// Per label, log P = c_g w_g log P_geometry + c_a w_a log P_appearance, normalized; the top-k
/// labels are kept, since semantically close confusions (mug for cup) matter later. c_g and c_a
/// are the calibration (perception/calibration.h), fitted on views in homes; 1 and 1 untrained.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "perception/object_features.h"

namespace seekbench::perception {

inline constexpr const char* kUnknownLabel = "unknown";

struct RecognizerParams {
  int neighbours{50};                // kd-tree neighbours of the geometric descriptor
  double geometry_temperature{1.0};  // in units of the descriptor's same-label spread
  double geometry_weight{1.0};
  double appearance_weight{1.0};
  int top_k{3};
  /// A candidate whose scaled geometric distance to every view exceeds this is unknown
  /// (segmentation fragments, objects the database lacks).
  double max_geometry_distance{8.0};

  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
  /// Every tunable with its range (core/params.h).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("neighbours", &neighbours, 1, 1000);
    a->Visit("geometry_temperature", &geometry_temperature, 0.001, 10.0);
    a->Visit("geometry_weight", &geometry_weight, 0.0, 10.0);
    a->Visit("appearance_weight", &appearance_weight, 0.0, 10.0);
    a->Visit("top_k", &top_k, 1, 20);
    a->Visit("max_geometry_distance", &max_geometry_distance, 0.0, 80.0);
  }
};

struct Recognition {
  std::string label;     // best label, or kUnknownLabel
  double confidence{0};  // combined posterior of the best label, in [0, 1]
  std::vector<std::pair<std::string, double>> top_k;  // (label, posterior), best first
  std::string geometry_label, appearance_label;       // each cue's own best (diagnostics)
  /// Per label of Recognizer::labels(), each cue's weighted log score before calibration
  /// (empty for a cue that did not apply, both empty for unknown): what calibration fits on.
  std::vector<float> geometry_score, appearance_score;
};

/// Thresholds of query-aware verification (verification.h), fitted with the temperatures.
struct VerificationThresholds {
  double accept{0.5};       // P(the best track is the target) at least this: found
  double reject{0.0};       // P(target on the table) below this: absent
  double associate_m{0.1};  // clusters of two views closer than this are one object
  /// Every table searched and none found: a best track holding at least this share of the
  /// home's summed P(target here) is accepted (on a last visit of its table).
  double eliminate{1.0};
};

/// Per-cue inverse temperatures: the combined log score is c_g x geometry + c_a x appearance;
/// and how sure the fused posteriors of a visit must be to decide.
struct RecognizerCalibration {
  double geometry{1.0};
  double appearance{1.0};
  VerificationThresholds verification;
};

/// One training view: its label and features.
struct LabelledView {
  std::string label;
  ObjectFeatures features;
};

struct RandomForestParams {
  int trees{100};
  int max_depth{20};
  std::uint64_t seed{1};
  /// The share of the inputs each split draws from, per forest (OpenCV's active variables):
  /// chosen by the calibrated likelihood on training-seed homes.
  double geometry_variables{0.1};    // of 3 + 308 + the HOG's
  double appearance_variables{0.3};  // of 3 + kColourBins
};

class Recognizer {
 public:
  Recognizer();
  ~Recognizer();
  Recognizer(const Recognizer&);
  Recognizer& operator=(const Recognizer&);

  /// Builds the VFH database and trains both forests. Views without a VFH or an appearance
  /// vector are skipped. @throws std::invalid_argument if none is usable.
  /// @param training_homes the homes whose views are among `views`, as their trainer names them
  ///   (kept so that nothing is calibrated or evaluated on them).
  static Recognizer Train(const std::vector<LabelledView>& views, const FeatureParams& features,
                          const RandomForestParams& forest, std::string provenance,
                          std::vector<std::string> training_homes = {});
  /// @throws std::runtime_error naming the file on a missing or malformed file.
  static Recognizer Load(const std::string& path);
  /// Writes atomically (temporary file, then rename; `.gz` compresses).
  /// @throws std::runtime_error.
  void Save(const std::string& path) const;

  /// @throws std::logic_error on an untrained recognizer.
  Recognition Recognize(const ObjectFeatures& f, const RecognizerParams& params) const;

  /// Posteriors from now on use `c` (the recognizer's data stays shared between copies).
  void set_calibration(const RecognizerCalibration& c) { calibration_ = c; }
  const RecognizerCalibration& calibration() const { return calibration_; }

  bool empty() const;
  const std::vector<std::string>& labels() const;  // sorted
  /// The index of `label` in labels(), or -1 if the recognizer does not know it.
  int LabelIndex(const std::string& label) const;
  const std::string& provenance() const;
  const std::vector<std::string>& training_homes() const;
  const FeatureParams& feature_params() const;
  int views() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
  RecognizerCalibration calibration_;
};

}  // namespace seekbench::perception
