#pragma once
/// The robot's brain for the walking skeleton: for each query it asks a SearchPolicy which
/// table next, plans and drives to the table's approach pose on the prior map, aims the head,
/// takes one RGB-D frame, segments the tabletop and recognizes what stands on it, and either
/// reports the object or moves on. It sees only Observations (DESIGN.md, agent boundary).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "perception/object_models.h"
#include "perception/recognizer.h"
#include "perception/tabletop.h"
#include "planning/occupancy_grid.h"
#include "planning/path_follower.h"
#include "planning/path_planner.h"
#include "planning/prior_map.h"
#include "planning/scan_matcher.h"
#include "planning/search_policy.h"
#include "planning/world_model.h"
#include "robots/shelly.h"

namespace seekbench::planning {

struct AgentParams {
  FollowerParams follower;
  GridParams grid;
  PathPlanParams plan;
  perception::TabletopParams tabletop;
  perception::RecognizerParams recognizer;
  double approach_distance_m{0.75};  // table edge to the robot's centre
  double head_settle_s{0.4};
  double head_tolerance_rad{0.02};
  double min_confidence{0.5};
  int cloud_stride{2};
  double nav_timeout_factor{3.0};  // give up on a table after this x the expected drive time
  /// When a view of a table shows something the robot cannot recognize (a partly occluded or
  /// cut-off object), look again from the table's other free side before moving on.
  bool second_view{true};
  /// Correct odometry by matching base-laser scans to the map's walls and furniture, at most
  /// every match_period_s; a match that would move the estimate more than max_jump_m is
  /// distrusted.
  bool localize{true};
  ScanMatchParams scan_match;
  double match_period_s{0.5};
  double max_jump_m{0.3};
};

/// One decision or outcome, for the judge, the report and the timeline.
struct AgentEvent {
  double stamp_s{0};
  /// query, choose, arrived, inspected, second_view, found, miss, unreachable, gave_up.
  /// "arrived" is logged once per table visit; the visit ends with "found" or "miss".
  std::string type;
  int table{-1};
  std::string detail;
  Eigen::Vector3d position_W{0, 0, 0};  // found: the object's estimated position
};

enum class QueryState { kIdle, kSearching, kFound, kNotFound };

class Agent {
 public:
  Agent(PriorMap map, robots::ShellyParams robot, perception::ObjectModelDb models,
        std::unique_ptr<SearchPolicy> policy, AgentParams params, Rng rng);

  /// The robot was placed and its odometry restarted at its true pose (the experimenter told
  /// it where it is): forget the scan-matching correction.
  void ResetLocalization();
  /// Begins the search for `query` (a label the robot knows). Tables are searched afresh.
  void StartQuery(const std::string& query, double stamp_s);
  /// One control tick.
  Command Step(const Observation& obs);

  QueryState state() const { return state_; }
  const std::vector<AgentEvent>& events() const { return events_; }
  const SearchPolicy& policy() const { return *policy_; }
  /// The approach pose of table i (facing its centre), fixed for the episode.
  const Pose2& ApproachPose(int table) const { return views_.at(table).front(); }
  /// All views of table i: the approach pose first, then the other free side, if any.
  const std::vector<Pose2>& Views(int table) const { return views_.at(table); }
  /// What the agent knows now: the prior map's rooms, doors and tables, where it believes it
  /// is, what it has recognized on which table, which tables it searched for the current
  /// query and where its policy believes the sought object is.
  const WorldModel& world() const { return world_; }
  /// Where the agent believes its base is: odometry corrected by scan matching.
  const Pose2& pose_estimate() const { return estimate_; }

 private:
  enum class Phase { kChoose, kNavigate, kAim, kCapture };
  void Log(double t, const std::string& type, int table, const std::string& detail = "",
           const Eigen::Vector3d& p = Eigen::Vector3d::Zero());
  double PathLength(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// Plans to views_[current_][view_] and starts driving; false (logged) if unreachable.
  bool DriveToView(const Pose2& pose, double t);
  void Perceive(const Observation& obs);
  Command Hold() const;
  void UpdateRobotNode(const Pose2& pose, double t);
  /// Odometry corrected by the latest accepted scan match.
  Pose2 Localize(const Observation& obs);

  PriorMap map_;
  robots::ShellyParams robot_;
  perception::ObjectModelDb models_;
  std::unique_ptr<SearchPolicy> policy_;
  AgentParams p_;
  Rng rng_;
  OccupancyGrid grid_;
  PathFollower follower_;
  std::vector<std::vector<Pose2>> views_;
  std::vector<std::vector<double>> table_distance_;  // between approach poses

  QueryState state_{QueryState::kIdle};
  Phase phase_{Phase::kChoose};
  std::string query_;
  std::vector<int> unvisited_;
  int current_{-1};
  std::size_t view_{0};  // index into views_[current_]
  double phase_start_s_{0};
  double nav_budget_s_{0};
  double last_stamp_s_{0};
  double head_pan_{0}, head_tilt_{0.35};
  std::vector<AgentEvent> events_;
  WorldModel world_;
  std::vector<NodeId> table_nodes_;  // per map table
  NodeId robot_node_, sought_node_;
  std::vector<Segment2> laser_segments_;
  Eigen::Isometry3d X_BL_;
  Pose2 correction_;  // map <- odometry: estimate = correction o odometry
  Pose2 estimate_;
  double last_match_s_{-1e18};
};

}  // namespace seekbench::planning
