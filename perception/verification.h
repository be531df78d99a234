#pragma once
/// Query-aware verification of one table: "is the target on this table, and which cluster is
/// it". Every view of the table (the close views of a visit and glimpses in passing) adds its
/// clusters' calibrated posteriors (calibration.h); clusters are tracked across views by their
/// centroids where their labels do not argue for two objects, and each track's posterior over
/// labels is the normalized product of its views' posteriors (Bayes with the recognizer's
/// uniform training prior, views taken as independent). The table's P(target here) =
/// 1 - prod over tracks (1 - P(track is the target)). Only a track a close view saw is found:
/// glimpses from afar point the robot to a table, they do not decide.
///
/// The thresholds a decision needs are fitted on visits of training homes for a stated
/// precision (FitVerification, `seekbench train calibration`): views are not independent, so
/// the fused posteriors are over-confident, and the thresholds, not the posteriors, carry the
/// stated precision.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "perception/recognizer.h"

namespace seekbench::perception {

/// One cluster of one view as verification sees it.
struct ClusterEvidence {
  Eigen::Vector3d centroid_W{0, 0, 0};
  /// The calibrated posterior per label of Recognizer::labels(); empty for a cluster the
  /// recognizer could not score (no usable features).
  std::vector<double> posterior;
};

/// Clusters' evidence from a recognizer's output, in the same order: the calibrated posterior
/// of each cluster's cue scores; a recognition without cue scores gives its top-k posteriors,
/// the rest of the mass spread evenly over the other labels (none without a top-k).
std::vector<ClusterEvidence> EvidenceOf(const std::vector<Eigen::Vector3d>& centroids_W,
                                        const std::vector<Recognition>& recognitions,
                                        const Recognizer& recognizer);

enum class Verdict { kFound, kAbsent, kUndecided };
const char* VerdictName(Verdict v);

/// The evidence gathered on one table for one target.
class TableEvidence {
 public:
  struct Track {
    Eigen::Vector3d centroid_W{0, 0, 0};  // of the latest view that saw it
    std::vector<double> log_posterior;    // summed over its views' posteriors; empty: unscored
    int views{0};
    int close_views{0};  // of which close views (AddView's `close`)
  };

  /// @param associate_m clusters of two views closer than this are one object.
  explicit TableEvidence(int labels = 0, double associate_m = 0.1);

  /// Adds one view's clusters: each is associated, nearest first and one to one, with the
  /// nearest track within associate_m, or starts a new track. A scored cluster and a scored
  /// track are not associated where their labels favour two objects: with L labels and the
  /// uniform prior, the Bayes factor of one object over two, L x sum_l P_track(l) P_cluster(l),
  /// is below 1. Returns each cluster's track.
  /// @param close a view the robot took to inspect the table, not a glimpse in passing.
  std::vector<int> AddView(const std::vector<ClusterEvidence>& clusters, bool close = true);

  int views() const { return views_; }
  const std::vector<Track>& tracks() const { return tracks_; }
  /// P(track i is the target) for target label index `target` (0 for an unscored track).
  double TargetProbability(int track, int target) const;
  /// The track a close view saw that is most likely the target, or -1 without a scored one.
  int BestTrack(int target) const;
  /// P(the target is on the table).
  double OnTableProbability(int target) const;
  /// Found where BestTrack's probability reaches `accept`; absent where OnTableProbability is
  /// below `reject` (and no track is unscored); otherwise undecided.
  Verdict Decide(int target, const VerificationThresholds& t) const;

 private:
  int labels_{0};
  double associate_m_{0.1};
  int views_{0};
  std::vector<Track> tracks_;
};

/// A visit of a training home's table with its ground truth: the views in the order taken, and
/// per view per cluster the label index of the object it segments (-1: none or several).
struct VisitSample {
  long long home{0};  // visits of one home share it
  std::vector<std::vector<ClusterEvidence>> views;
  std::vector<std::vector<int>> truth;
  /// Label indices to verify against: the home's objects' labels (present on the table or not).
  std::vector<int> targets;
};

/// One accept threshold's found decisions (reject 0): their precision and recall.
struct VerificationPoint {
  double accept{0}, precision{0}, recall{0};
  int found{0};
};

/// The outcome of fitted thresholds on the samples' visits, each target of each visit decided
/// after as many views as it takes (at most all its views).
struct VerificationFit {
  VerificationThresholds thresholds;
  double precision_target{0.9}, miss_rate_target{0.05};
  int decisions{0};                // (visit, target) pairs
  int present{0};                  // of which the target was on the table
  int found{0}, found_right{0};    // decided found; of which the right object
  int absent{0}, absent_wrong{0};  // decided absent; of which the target was there
  int undecided{0};
  /// (home, target) pairs that no visit found, decided by elimination over all their visits
  /// (every view fused): accepted at the `eliminate` share, and of those the right object.
  int elimination_pairs{0}, eliminated{0}, eliminated_right{0};
  /// FitVerification's accept thresholds tried, strictest first.
  std::vector<VerificationPoint> curve;
  double precision() const { return found ? static_cast<double>(found_right) / found : 0.0; }
  /// Of the visits where the target was on the table, the share decided found and right.
  double recall() const { return present ? static_cast<double>(found_right) / present : 0.0; }
};

/// Decides every (visit, target) of `samples` with `t`, then, per (home, target) that no visit
/// found, by elimination.
VerificationFit EvaluateVerification(const std::vector<VisitSample>& samples,
                                     const VerificationThresholds& t);

/// The lowest accept threshold whose found decisions reach `precision` (and every stricter one
/// does), then the highest reject threshold whose absent decisions are wrong for at most
/// `miss_rate` of the visits where the target was there, then the lowest elimination share
/// whose acceptances reach `precision`; clusters tracked within associate_m.
/// @throws std::invalid_argument without a visit where a target is on the table, or with
/// precision outside (0, 1) or miss_rate outside [0, 1).
VerificationFit FitVerification(const std::vector<VisitSample>& samples, double precision,
                                double miss_rate, double associate_m);

}  // namespace seekbench::perception
