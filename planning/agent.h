#pragma once
/// The robot's brain: an executive that, at every decision, plans the delivery from its world
/// model (task_planner.h) and runs the plan's first action. Where the object is unknown that is
/// ask_oracle: it asks its SearchPolicy which table next and writes the answer into the world
/// model. It then drives to the table's approach pose on an occupancy grid of the prior map
/// that the base laser keeps up to date (replanning when what it sees blocks the path, backing
/// off when stuck, marking doors it finds closed), aims the head, takes one RGB-D frame,
/// crops it to the table (cognitive attention), segments the tabletop and recognizes what
/// stands on it, and either reports the object or
/// plans again. Where the prior map lacks the tables, it explores the nearest frontier whenever
/// no found table is left, and adds the tables its camera finds (agent_explore.cc). It sees
/// only Observations (DESIGN.md, agent boundary).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "perception/inspect.h"
#include "perception/query.h"
#include "perception/recognizer.h"
#include "perception/semantic_memory.h"
#include "perception/table_detection.h"
#include "perception/word_vectors.h"
#include "planning/agent_params.h"
#include "planning/frontier.h"
#include "planning/grasp_planner.h"
#include "planning/occupancy_grid.h"
#include "planning/path_follower.h"
#include "planning/path_planner.h"
#include "planning/prior_map.h"
#include "planning/scan_matcher.h"
#include "planning/search_policy.h"
#include "planning/world_model.h"
#include "robots/shelly.h"

namespace seekbench::planning {

/// One decision or outcome, for the judge, the report and the timeline.
struct AgentEvent {
  double stamp_s{0};
  /// query, plan, ask_oracle, choose, replan, recovery, door_blocked, door_open, arrived,
  /// inspected, verify, second_view, glimpse, divert, found, miss, unreachable, gave_up;
  /// exploring: explore (drive to a frontier), table_found, frontier_done;
  /// delivering: grasp_plan, grasp_approach, grasp_look, grasped, grasp_failed, go_to_person,
  /// hand_over, failed. "arrived" is logged once per table visit; the visit ends with "found"
  /// or "miss".
  std::string type;
  int table{-1};
  std::string detail;
  Eigen::Vector3d position_W{0, 0, 0};  // found: the object's estimated position
};

/// kSearching lasts until the query ends: found (find task), delivered (deliver task), not
/// found, or failed (a delivery that could not be completed: failure_reason() says why).
/// kLearning: the passive learning phase (StartPassiveLearning), then kIdle.
/// kRanked: a rank-only query (AgentParams::rank_only) ended with its first choice.
enum class QueryState {
  kIdle,
  kSearching,
  kFound,
  kDelivered,
  kNotFound,
  kFailed,
  kLearning,
  kRanked
};

class Agent {
 public:
  Agent(PriorMap map, robots::ShellyParams robot, perception::Recognizer recognizer,
        std::unique_ptr<SearchPolicy> policy, AgentParams params, Rng rng);

  /// The robot was placed and its odometry restarted at its true pose (the experimenter told
  /// it where it is): forget the scan-matching correction.
  void ResetLocalization();
  /// The semantic model (word vectors) of the PLSA and of query understanding; without one,
  /// requests must name a label and only direct matching ranks tables.
  void SetWordVectors(std::shared_ptr<const perception::WordVectors> words);
  /// The PLSA's passive learning (thesis ch. 4 sec. 4): for `seconds` the robot wanders from
  /// table to table (a random one each time), and every picture of a table it takes teaches the
  /// semantic memory; state() is kLearning until then.
  void StartPassiveLearning(double seconds, double stamp_s);
  /// Begins the search for `request`, plain English ("bring me the plush", "a toy that is not
  /// a ball") or a label. The request is parsed (perception/query.h); the object sought is the
  /// label it names, or else the label most similar to it. Tables are searched afresh.
  void StartQuery(const std::string& request, double stamp_s);
  /// The label the current request was resolved to.
  const std::string& sought_label() const { return query_; }
  /// The PLSA's semantic similarity of the current request to each table when it was asked
  /// (nullopt: no picture of the table, or no known word).
  const std::vector<std::optional<double>>& request_similarity() const { return request_ss_; }
  const perception::SemanticMemory& semantic_memory() const { return memory_; }
  /// Every picture that taught the semantic memory, with its table, in order (the buffer
  /// keeps only the last ones).
  const std::vector<std::pair<int, perception::LabelledImage>>& learned_images() const {
    return learned_;
  }
  /// One control tick.
  Command Step(const Observation& obs);

  QueryState state() const { return state_; }
  /// kFailed: a short code (no_grasp, grasp_failed, person_unreachable) and a colon and detail.
  const std::string& failure_reason() const { return failure_; }
  /// True while the gripper holds what the robot grasped (it believes).
  bool holding() const { return holding_; }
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
  /// The agent's map: the prior map and, where it explores, the tables it found (in the
  /// order found; event table indices refer to these).
  const PriorMap& map() const { return map_; }
  /// Where the agent believes its base is: odometry corrected by scan matching.
  const Pose2& pose_estimate() const { return estimate_; }

 private:
  enum class Phase { kChoose, kNavigate, kRecover, kAim, kCapture, kGraspLook, kArm };
  /// What the current drive is for: a view of a table, a base pose to grasp from, or the
  /// person to hand the object to.
  enum class Goal { kView, kGrasp, kGraspFinal, kPerson, kExplore };
  /// One arm move: joint and gripper targets reached by linear interpolation.
  struct ArmMove {
    std::array<double, 4> q;
    double gripper_m;
    double duration_s;
  };
  void Log(double t, const std::string& type, int table, const std::string& detail = "",
           const Eigen::Vector3d& p = Eigen::Vector3d::Zero());
  double PathLength(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// Plans to views_[current_][view_] and starts driving; false (logged) if unreachable.
  /// A non-empty `replan_reason` logs a replan instead of a choice.
  bool DriveToView(const Pose2& pose, double t, const std::string& replan_reason = "");
  /// Plans to `goal` and starts driving there for `purpose`; false (logged) if unreachable.
  bool DriveTo(const Pose2& goal, Goal purpose, const Pose2& pose, double t,
               const std::string& replan_reason);
  /// The current drive failed (unreachable, stuck, timed out): drop the table, try the next
  /// grasp pose, or fail the delivery, by what the drive was for.
  void DriveFailed(double t, const std::string& why);
  /// Delivery (agent_delivery.cc): grasp what was found, carry it, hand it over.
  bool StartGrasp(const Pose2& pose, double t);
  bool NextGraspPose(const Pose2& pose, double t);
  Command GraspLook(const Observation& obs, const Pose2& pose, double t);
  Command RunArm(const Observation& obs, const Pose2& pose, double t);
  /// At the grasp pose: the arm's moves for the grasp, or the next pose if out of reach.
  void StartArmGrasp(const Observation& obs, const Pose2& pose, double t);
  bool GoToPerson(const Pose2& pose, double t);
  void Fail(double t, const std::string& code, const std::string& detail);
  /// The arm and gripper while driving or waiting: folded and open, or holding the object.
  void SetArm(Command* cmd) const;
  void Perceive(const Observation& obs);
  perception::TableRegion RegionOf(int table) const;
  /// Unsearched tables other than the current one that the head camera sees now and were not
  /// glimpsed within glimpse_period_s.
  std::vector<int> GlimpseTables(const Observation& obs, const Pose2& pose, double t) const;
  /// Inspects the glimpsed tables in obs' frame; true if it diverted to one showing the query.
  bool Glimpse(const Observation& obs, const Pose2& pose, double t);
  /// Exploration (agent_explore.cc): drive to the nearest frontier (false if none is left).
  bool Explore(const Pose2& pose, double t);
  /// Marks what an RGB-D frame shows above the base laser's plane as obstacles, and searches it
  /// for tables not in the map, adding (or, seen better, growing) them; true if any was added.
  bool DetectNewTables(const Observation& obs, const Pose2& pose, double t);
  /// Table `k`, found while exploring, was seen larger: its extents grow to `grown`.
  void GrowTable(int k, const MapTable& grown, double t);
  /// Adds a found table to the map, the grid, the world model and this query's candidates;
  /// false (nothing added) if it has no view the camera has seen free.
  bool AddTable(const MapTable& table, double t);
  Command Hold() const;
  /// The PLSA (agent_semantics.cc): a picture of `table` teaches the semantic memory if
  /// attention had it in view and the table's last picture is learn_period_s old.
  void Learn(int table, const perception::Inspection& view, double t);
  /// Passive learning: drive to a view of another table, chosen at random.
  bool ChooseWander(const Pose2& pose, double t);
  /// The label a parsed request names, or the most similar one; logs the resolution.
  std::string ResolveRequest(const std::string& request, double t);
  /// The semantic memory's view of the current request, for the policy.
  void AddSemantics(SearchContext* ctx) const;
  void UpdateRobotNode(const Pose2& pose, double t);
  /// Plans again to the current view, keeping this view's replan and recovery counts and the
  /// drive time left; drops the table (false) if no path is left.
  bool Replan(const Pose2& pose, double t, const std::string& why);
  /// Runs the task planner until its first action moves the robot (true) or the query ends.
  bool Decide(const Pose2& pose, double t);
  /// Drops table `table` from this query's candidates (unreachable, or inspected).
  void Drop(int table);
  /// Replans (or, exploring, chooses again) if what was seen blocks the current path.
  void CheckPath(const Pose2& pose, double t);
  /// Marks the base scan in the grid; replans if the path is blocked now.
  void SeeObstacles(const Observation& obs, const Pose2& pose);
  void UpdateDoors(double t);
  /// The first point of the current path from the carrot's segment on that is not free.
  std::optional<Eigen::Vector2d> PathBlockedAt() const;
  /// `cmd` without motion toward laser points within safety_distance_m of the footprint, the
  /// map within map_guard_distance_m and seen obstacles within seen_guard_distance_m.
  Command Guard(Command cmd) const;
  /// Odometry corrected by the latest accepted scan match.
  Pose2 Localize(const Observation& obs);

  // Delivery.
  Goal goal_{Goal::kView};
  Pose2 drive_goal_;
  std::optional<GraspTarget> found_target_;  // what was found, as perceived
  NodeId found_node_;                        // its world-model node
  GraspPlan grasps_;
  std::size_t grasp_index_{0};
  int grasp_attempts_{0};
  std::vector<ArmMove> arm_moves_;
  std::size_t arm_move_{0};
  std::array<double, 4> arm_from_{};
  double gripper_from_{0.04};
  bool holding_{false};
  bool handing_over_{false};
  std::string failure_;

  // The PLSA and query understanding.
  std::shared_ptr<const perception::WordVectors> words_;
  perception::SemanticMemory memory_{nullptr, 0, 1};
  std::vector<std::pair<int, perception::LabelledImage>> learned_;
  std::vector<double> last_learn_s_;  // per table
  std::string request_;               // as asked
  perception::ParsedQuery parsed_;
  perception::Embedding request_vector_;
  std::vector<std::optional<double>> request_ss_;
  double learn_until_s_{0};
  int wander_table_{-1};
  Rng wander_rng_{0};  // the passive phase's own stream: the same for every policy

  // Exploration.
  std::vector<Eigen::Vector2d> frontier_blacklist_;
  std::vector<perception::TableRegion> not_tables_;  // planes in no room: never tables
  double last_detect_s_{-1e18};
  bool detect_pending_{false};
  bool scanned_{false};  // a base scan was integrated into the grid

  PriorMap map_;
  robots::ShellyParams robot_;
  perception::Recognizer recognizer_;
  std::unique_ptr<SearchPolicy> policy_;
  AgentParams p_;
  Rng rng_;
  OccupancyGrid grid_;
  PathFollower follower_;
  std::vector<std::vector<Pose2>> views_;
  std::vector<std::vector<double>> table_distance_;  // between approach poses
  bool distances_stale_{false};  // a door's state changed: table_distance_ is replanned
  /// Adds table t's outline to the guard's segments.
  void GuardTable(const MapTable& t);
  /// Path lengths between the tables' approach poses on the grid as it is now.
  void UpdateTableDistances();

  QueryState state_{QueryState::kIdle};
  Phase phase_{Phase::kChoose};
  std::string query_;
  std::vector<int> unvisited_;
  int current_{-1};
  std::size_t view_{0};  // index into views_[current_]
  /// The best "likely" sighting of the query during this visit (all views): a score (> 0 for
  /// a best label) and its position; accepted at the last view if no view confirmed it.
  std::optional<std::pair<double, GraspTarget>> visit_likely_;
  std::optional<CameraIntrinsics> intrinsics_;  // from the first frame
  std::vector<double> last_glimpse_s_;          // per table
  bool glimpse_pending_{false};
  double phase_start_s_{0};
  double nav_budget_s_{0};
  double last_stamp_s_{0};
  double head_pan_{0}, head_tilt_{0.35};
  std::vector<AgentEvent> events_;
  WorldModel world_;
  std::vector<NodeId> table_nodes_;  // per map table
  std::vector<NodeId> door_nodes_;   // per map door
  NodeId robot_node_, sought_node_, person_node_;
  bool place_person_{false};
  std::vector<Eigen::Vector2d> scan_B_;  // the latest base scan's points, base frame
  int replans_{0}, recoveries_{0};       // for the current view
  Eigen::Vector2d progress_anchor_{0, 0};
  double progress_anchor_s_{0};
  Eigen::Vector2d backoff_dir_B_{0, 0};
  Eigen::Vector2d last_v_B_{0, 0};        // the base velocity last commanded while navigating
  std::vector<std::string> unreachable_;  // tables given up as unreachable this query
  std::vector<Segment2> laser_segments_;
  std::vector<Segment2> guard_segments_;  // walls, furniture and table outlines
  Eigen::Isometry3d X_BL_;
  Pose2 correction_;  // map <- odometry: estimate = correction o odometry
  Pose2 estimate_;
  double last_match_s_{-1e18};
};

}  // namespace seekbench::planning
