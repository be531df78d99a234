#pragma once
/// Calibration of the recognizer's posteriors (thesis ch. 8's recognizer gives scores, not
/// probabilities). Each cue's log score gets its own temperature, fitted by maximum likelihood
/// on recognized clusters of views in homes of training seeds (`seekbench train calibration`):
/// log P(l) = c_g x geometry(l) + c_a x appearance(l) - log Z.
///
/// Why two temperatures and not Platt or isotonic: the posterior is over 73 labels, and a
/// per-label mapping has too few samples per label to fit; one temperature per cue keeps each
/// cue's ranking, corrects their relative weight for the homes' domain shift (the recognizer is
/// trained on lone catalog objects), and its negative log-likelihood is convex in (c_g, c_a),
/// so Newton's method finds the one optimum.

#include <string>
#include <utility>
#include <vector>

#include "perception/recognizer.h"

namespace seekbench::perception {

/// One recognized cluster whose true label is known: the cue scores of its Recognition.
struct CalibrationSample {
  std::vector<float> geometry, appearance;  // per label (either may be empty)
  int label{-1};                            // index into Recognizer::labels()
};

/// The posterior over labels that calibration `c` gives a sample's scores.
std::vector<double> CalibratedPosterior(const std::vector<float>& geometry,
                                        const std::vector<float>& appearance,
                                        const RecognizerCalibration& c);

/// Per sample: (top-1 posterior, top-1 is the sample's label) under `c`.
std::vector<std::pair<double, bool>> TopOne(const std::vector<CalibrationSample>& samples,
                                            const RecognizerCalibration& c);

struct CalibrationFit {
  RecognizerCalibration calibration;
  double nll_before{0}, nll_after{0};  // mean negative log-likelihood at (1, 1) and fitted
  int samples{0};
  int iterations{0};
};

/// Maximum-likelihood (c_g, c_a), each in [0.01, 100], by projected Newton steps with
/// backtracking. @throws std::invalid_argument without samples.
CalibrationFit FitCalibration(const std::vector<CalibrationSample>& samples);

/// Equal-width bins of top-1 confidence: the reliability diagram's data.
struct ReliabilityBin {
  double lower{0}, upper{0};
  int count{0};
  double mean_confidence{0}, accuracy{0};
};
std::vector<ReliabilityBin> Reliability(const std::vector<std::pair<double, bool>>& top1,
                                        int bins = 15);
/// Expected calibration error: sum over bins of count/N x |accuracy - mean confidence|.
/// NaN without samples.
double ExpectedCalibrationError(const std::vector<std::pair<double, bool>>& top1, int bins = 15);

/// A fitted calibration as a models folder keeps it, tied to one recognizer.
struct CalibrationRecord {
  RecognizerCalibration calibration;
  std::string recognizer_provenance;  // Recognizer::provenance() of the recognizer fitted for
  std::string provenance;             // what it was fitted on: a cache key
  int samples{0};
  double nll_before{0}, nll_after{0};
  double ece_before{0}, ece_after{0};
  /// The verification thresholds' fit (verification.h, in `calibration.verification`): the
  /// precision and the miss rate asked for, how many (visit, target) decisions it was fitted on,
  /// and the precision and recall they reached there.
  double verify_precision_target{0.9}, verify_miss_rate_target{0.05};
  int verify_decisions{0};
  double verify_precision{0}, verify_recall{0};
};

/// Writes atomically (temporary file, then rename). @throws std::runtime_error.
void SaveCalibration(const CalibrationRecord& record, const std::string& path);
/// @throws std::runtime_error naming the file and the key on a missing or malformed file.
CalibrationRecord LoadCalibration(const std::string& path);

}  // namespace seekbench::perception
