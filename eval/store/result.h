#pragma once
/// One scored query-episode: the unit the result store keeps and the summary aggregates.

#include <optional>
#include <stdexcept>
#include <string>

namespace seekbench::eval {

/// A row's verdict: the query succeeded or failed (failure_reason says how).
enum class RowStatus { kSuccess, kFailure };
/// "success" or "failure", as the store, the exports and the row transport write it.
inline const char* RowStatusName(RowStatus s) {
  return s == RowStatus::kSuccess ? "success" : "failure";
}
/// @throws std::invalid_argument for a text other than "success" or "failure".
inline RowStatus ParseRowStatus(const std::string& text) {
  if (text == "success") return RowStatus::kSuccess;
  if (text == "failure") return RowStatus::kFailure;
  throw std::invalid_argument("a row status '" + text + "'; expected \"success\" or \"failure\"");
}

/// Key: (suite, scenario_hash, seed, policy, query_index, code_version).
struct ResultRow {
  std::string suite;
  std::string scenario;       // scenario name
  std::string scenario_hash;  // hex FNV-1a of the resolved scenario YAML
  /// The suite variant (scenarios::SuiteVariant::id): the scenario name, plus the sweep point.
  std::string variant;
  std::string params;  // the sweep point as a JSON object, "" without a sweep
  long long seed{0};
  std::string policy;
  int query_index{0};
  std::string query;     // the requested category, e.g. "mug"
  std::string request;   // the words asked, e.g. "coffee mug" (queries.wording)
  int target_table{-1};  // the scene table that held the target
  /// The PLSA's semantic similarity of the request to each scene table when it was asked, as
  /// a JSON array in table order (null: no picture of the table); "" when not computed.
  std::string semantic_scores;
  std::string fallback;  // an informed policy's first fallback and why, "" if none
  std::string code_version;
  std::string privileges;  // comma-separated, "" when none ("ground_truth_container")
  RowStatus status{RowStatus::kFailure};
  std::string failure_reason;  // "" on success; e.g. "not_found", "wrong_object", "timeout",
                               // "sim_diverged", "crash: SIGSEGV"
  bool first_correct{false};   // first container visited holds the target
  std::optional<double> time_to_container_s;  // sim time to reach the right container
  double path_length_m{0.0};
  int containers_visited{0};
  /// Success weighted by path length (Anderson et al. 2018): success x l / max(path, l), with
  /// l the shortest path on the true floor plan from the query's start to the right table's
  /// approach pose; null when no path reaches it.
  std::optional<double> spl;
  int collisions{0};  // contacts begun between the robot and anything but the floor
  std::optional<double> localization_error_m;      // mean |estimate - truth| over the query
  std::optional<double> localization_error_max_m;  // and its maximum
  int replans{0};           // paths replanned around what the laser saw, and recoveries when stuck
  double sim_time_s{0.0};   // sim time the query took
  double wall_time_s{0.0};  // wall-clock time of the whole episode (not compared in tests)
  std::string trajectory_hash;  // hex FNV-1a of the quantized true base trajectory
  /// What the robot pointed at when it answered found: the true object nearest the reported
  /// position (by distance to its bounding box) and that distance; "" and null otherwise.
  std::string reported_object;
  std::optional<double> reported_distance_m;
  /// The horizontal distance from the reported position to the target's true centre.
  std::optional<double> target_offset_m;
  /// Objects near the robot left without a physics carrier during the query (they did not
  /// collide; sim/resting_objects.h): the most at once, and the sim time any was left.
  int uncarried_objects{0};
  double uncarried_s{0.0};
  /// A fetch's stages (HomeRobot OVMM's), each the sim time from the query's start at which
  /// the judge saw it reached, null if not: found (the target reported, within the found
  /// tolerance of where it stood when asked), picked (lifted 5 cm and held by the hand 2 s),
  /// carried (brought over the person's palms in the hand, no drop since), delivered (the
  /// target rests in the person's palms once the hand has gone). A find query has found_s
  /// alone.
  std::optional<double> found_s, picked_s, carried_s, delivered_s;
  int grasp_attempts{0};  // arm grasps that closed the fingers
  int drops{0};           // the target out of the hand after a pick
  int arm_collisions{0};  // contacts begun between the arm and anything but the target
  /// Verification (perception/verification.h): the frames the robot inspected tables with
  /// (glimpses aside), the sim time its visits took from arrival to their verdict (other
  /// views' drives included), and the verdict of its last visit of the target's table:
  /// "found", "absent", "undecided", or "" (not visited, or no verdict).
  int views_taken{0};
  double verification_s{0.0};
  std::string decision;
};

}  // namespace seekbench::eval
