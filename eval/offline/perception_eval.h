#pragma once
/// `seekbench eval perception`: the geometry-aware perception measured against ground truth.
/// For each seed's home, views the robot would take of each table (a free pose 0.6-2.5 m from
/// the table's edge that sees it, head aimed at its centre, depth noise on) are rendered with
/// a per-pixel geom-id image; the agent's pipeline runs on each view and is scored:
/// - tables: detection (RANSAC over the full frame) recall of the viewed table, precision of
///   all detections against every table of the home, height error;
/// - segmentation: per object on the viewed table with enough points in the view, the IoU of
///   its best cluster with its true points (recall at IoU >= 0.5), cluster precision;
/// - recognition: top-1 and top-3 of the matched clusters against the true category (the
///   homes' instances are new to the recognizer: other seeds, sizes and colours), confusions;
/// - position: distance of the cluster's centroid to the object's true centre.

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "perception/calibration.h"
#include "perception/inspect.h"
#include "perception/recognizer.h"
#include "perception/table_detection.h"
#include "perception/verification.h"
#include "scenarios/scenario.h"

namespace seekbench::eval {

struct PerceptionEvalParams {
  int views_per_table{4};
  double min_distance_m{0.6}, max_distance_m{2.5};  // robot centre to the table's edge
  double near_distance_m{1.5};                      // the targets hold for views this close
  int min_visible_points{30};  // an object with fewer points in the view is not scored
  double match_iou{0.5};
  perception::InspectParams inspect;
  perception::TableDetectionParams tables;
};

/// One rendered view with its ground truth.
struct PerceptionView {
  long long seed{0};
  int table{-1};
  double distance_m{0};
  RgbdFrame frame;
  Eigen::Isometry3d X_WC{Eigen::Isometry3d::Identity()};
  perception::TableRegion region;  // the viewed table, as the prior map gives it
  std::vector<perception::TableRegion> all_tables;
  std::vector<int> pixel_object;  // per pixel: object index in `objects`, or -1
  struct Object {
    std::string category;
    Eigen::Vector3d centre_W;
    Eigen::Vector3d size_m;
    int table{-1};
  };
  std::vector<Object> objects;
};

/// Renders the views of every table of every seed's home (seeded, reproducible).
/// @param progress called after each seed with (done, total).
std::vector<PerceptionView> RenderPerceptionViews(
    const scenarios::Scenario& scenario, const std::vector<long long>& seeds,
    const PerceptionEvalParams& params, const std::function<void(int, int)>& progress = {});

/// Figures over a set of views.
struct PerceptionFigures {
  int views{0};
  int tables_in_view{0}, tables_detected{0};
  int detections{0}, detections_true{0};
  std::vector<double> table_height_error_m;
  int objects_visible{0}, objects_segmented{0};
  int clusters{0}, clusters_matched{0};
  double iou_sum{0};
  int recognized{0}, top1{0}, top3{0};
  std::vector<double> position_error_m;
  std::map<std::pair<std::string, std::string>, int> confusion;  // (true, predicted)
  std::vector<double> pipeline_ms;  // attention + segmentation + recognition per view
  /// Per recognized object: (top-1 confidence, top-1 right), with the recognizer's calibration
  /// and without it (both cues' temperatures 1), for the reliability diagram.
  std::vector<std::pair<double, bool>> top1_confidence, raw_top1_confidence;
  /// Per recognized object of a label the recognizer knows: its cue scores (what
  /// `train calibration` fits on).
  std::vector<perception::CalibrationSample> samples;

  double table_recall() const;
  double table_precision() const;
  double segmentation_recall() const;
  double segmentation_precision() const;
  double mean_iou() const;
  double top1_accuracy() const;
  double top3_accuracy() const;
  double ece() const;      // expected calibration error of top1_confidence
  double raw_ece() const;  // the same, uncalibrated
};

/// The clusters of one near view with their cue scores and ground truth: what verification's
/// thresholds are fitted on (`train calibration`).
struct ClusterView {
  long long seed{0};
  int table{-1};
  std::vector<Eigen::Vector3d> centroids_W;
  /// Per cluster: its cue scores, labelled with the label index of the object that has most of
  /// its points if that is at least half of them, else -1.
  std::vector<perception::CalibrationSample> clusters;
  std::vector<int> home_labels;  // label indices of the home's objects the recognizer knows
};

/// How the clusters of one view meet the true objects of its table.
struct ViewMatch {
  /// Per cluster: whose it is, as the judge would tell from a grasp of its centroid (the
  /// object holding most of its points, if that is at least half of them; else -1), and its
  /// best IoU with any object.
  std::vector<int> cluster_owner;
  std::vector<double> cluster_iou;
  /// Per object of the viewed table with at least `min_visible_points` points in the view, in
  /// index order: the cluster of best IoU with it (-1: none overlaps) and that IoU.
  struct Object {
    int object{-1};
    int cluster{-1};
    double iou{0};
  };
  std::vector<Object> objects;
};

ViewMatch MatchView(const PerceptionView& view, const perception::SegmentedView& segmented,
                    int min_visible_points);

struct PerceptionEvaluation {
  PerceptionFigures near, all;  // views within near_distance_m, and every view
  std::vector<ClusterView> near_views;
};

/// One visit per (seed, table) of `views`, its views in order, its clusters' posteriors under
/// calibration `c`, its targets the home's labels.
std::vector<perception::VisitSample> VisitSamples(const std::vector<ClusterView>& views,
                                                  const perception::RecognizerCalibration& c);

PerceptionEvaluation EvaluatePerception(const std::vector<PerceptionView>& views,
                                        const perception::Recognizer& recognizer,
                                        const PerceptionEvalParams& params);

/// The p-quantile (0..1) of `v` (linear interpolation); NaN when empty.
double Quantile(std::vector<double> v, double p);

/// A reliability diagram: per confidence bin, the accuracy of the calibrated top-1 (bars) and
/// of the uncalibrated one (dots), against the diagonal of perfect calibration.
void WriteReliabilityPng(const PerceptionFigures& f, const std::string& title,
                         const std::string& path);

/// A confusion-matrix picture (rows: true label, columns: predicted), labels along both axes.
void WriteConfusionPng(const PerceptionFigures& f, const std::vector<std::string>& labels,
                       const std::string& path);

}  // namespace seekbench::eval
