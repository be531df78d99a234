#pragma once
/// What the agent knows, in one place: the world model's graph (world_model.h) and its metric
/// layers (the map with the tables found so far, the occupancy grid, the tables' views, the pose
/// estimate, the latest base scan, the PLSA's semantic memory). Updaters (updaters.h) write it
/// from observations; behaviours (behaviour.h) read it and record in it what they found; the
/// task planner plans from its graph. Nothing in it comes from the simulator.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/types.h"
#include "perception/query.h"
#include "perception/semantic_memory.h"
#include "perception/tabletop.h"
#include "perception/verification.h"
#include "perception/word_vectors.h"
#include "planning/agent_params.h"
#include "planning/grasp_planner.h"
#include "planning/occupancy_grid.h"
#include "planning/prior_map.h"
#include "planning/scan_matcher.h"
#include "planning/world_model.h"
#include "robots/shelly.h"

namespace seekbench::planning {

/// The request being served, as understood (request.h).
struct Request {
  std::string text;   // as asked
  std::string label;  // the label sought
  perception::ParsedQuery parsed;
  perception::Embedding vector;
};

/// Who asked for a delivery, as they say with the request: where the middle of their palms
/// is, held out to take the object, and which way they face (the robot hands over from there).
struct Caller {
  Eigen::Vector3d palm_W{0, 0, 0};
  double facing_yaw_rad{0};
};

/// What the hand holds, as the grasp saw it: its box in the gripper frame G.
struct HeldBox {
  Eigen::Isometry3d X_GO{Eigen::Isometry3d::Identity()};
  Eigen::Vector3d half_m{0, 0, 0};
};

/// What query-aware verification (perception/verification.h) has gathered on one table for the
/// current request: the evidence fused over its views (glimpses included), and per track the
/// object as its latest view segmented it.
struct TableSightings {
  perception::TableEvidence evidence;
  std::vector<GraspTarget> objects;  // per track of `evidence`
  bool visited{false};               // a visit ended here, absent or undecided
  bool revisit{false};               // the table is visited again by elimination
};

struct Knowledge {
  /// The prior map's rooms, doors and tables as graph nodes and grid cells, and the views of
  /// every table (none for a table with no free approach pose: it is unreachable for good).
  Knowledge(PriorMap map, const robots::ShellyParams& robot, const AgentParams& params);

  // The graph and its metric layers.
  PriorMap map;  // the prior map and the tables found, in the order found
  OccupancyGrid grid;
  WorldModel graph;
  std::vector<std::vector<Pose2>> views;  // per table: the approach pose, then another side
  std::vector<NodeId> table_nodes;        // per map table
  std::vector<NodeId> door_nodes;         // per map door
  NodeId robot, sought, person;
  std::vector<Segment2> laser_segments;  // the map's walls and furniture
  std::vector<Segment2> guard_segments;  // those and the tables' outlines
  /// Counts the updaters' changes a plan may depend on (doors, tables found, sightings in
  /// passing); the executive replans when it moves.
  int revision{0};
  /// Counts the grid's changes from sensing; a drive checks its path when it moves.
  int grid_revision{0};

  // The robot's own state, as estimated.
  Pose2 estimate;                               // map <- base: odometry corrected by scan matching
  std::vector<Eigen::Vector2d> scan_B;          // the latest base scan's returns, base frame
  bool scanned{false};                          // a base scan was integrated into the grid
  std::optional<CameraIntrinsics> intrinsics;   // from the first frame
  double head_pan_rad{0}, head_tilt_rad{0.35};  // where the head is commanded
  /// Where the arm carries what it holds: the first of the carry poses free with it (Grasp).
  robots::ArmQ carry_arm_rad{};
  /// While the robot holds an object: since when no finger pad has touched it (-1: they do);
  /// once it is lost, why ("" while held or holding nothing).
  double hold_lost_since_s{-1.0};
  Eigen::Vector3d hold_lost_at_W{0, 0, 0};  // where the hand was then (estimated)
  std::string slipped;
  std::optional<HeldBox> held_box;  // set by the grasp that holds it
  NodeId grasped_from;              // the container the held object was taken from
  int regrasps{0};                  // grasps again after a slip, this query
  std::string first_slip;           // the first slip's account, this query
  bool letting_go{false};           // the hand opens to give it away: no slip

  // The delivery's person, if they said where they are (else they stand where the query began).
  std::optional<Caller> caller;

  // Frames asked for, and what the tables' search keeps.
  bool glimpse_pending{false};  // a frame for glimpses comes with the next tick
  bool detect_pending{false};   // a frame for table finding comes with the next tick
  double last_detect_s{-1e18};
  std::vector<perception::TableRegion> not_tables;  // planes in no room: never tables
  std::vector<Eigen::Vector2d> frontier_blacklist;  // frontiers reached or out of reach
  bool frontiers_exhausted{false};                  // for the current request

  // The request and what was found for it.
  Request request;
  std::vector<TableSightings> sightings;  // per table seen since the request (grown as seen)
  std::optional<GraspTarget> found;       // the object accepted for the request, as perceived
  NodeId found_node;                      // its object node

  // The PLSA.
  perception::SemanticMemory memory{nullptr, 0, 1};
  std::vector<std::pair<int, perception::LabelledImage>> learned;  // every picture, in order
  std::vector<double> last_learn_s;                                // per table
  std::vector<double> last_glimpse_s;                              // per table
  /// Path lengths between the tables' approach poses; stale after a door or table changed.
  std::vector<std::vector<double>> table_distance;
  bool distances_stale{false};

  /// @throws std::logic_error for a table with no view (never a candidate).
  const Pose2& ApproachPose(int table) const {
    if (views.at(table).empty()) {
      throw std::logic_error("table " + map.tables.at(table).name + " has no free approach pose");
    }
    return views[table].front();
  }
  /// Every table reachable again but those with no view (a new query or passive phase).
  void ResetReach();
  perception::TableRegion RegionOf(int table) const;
  /// The map table whose node is `id`, or -1.
  int TableOf(NodeId id) const;
  /// Tables not searched for the current request and not given up as unreachable, in map order.
  std::vector<int> Candidates() const;
  /// Tables given up as unreachable for the current request, in map order.
  std::vector<std::string> Unreachable() const;
  /// Table `table` is no candidate any more: inspected, or out of reach (recorded as such if not
  /// searched). The belief that the object is there goes.
  void Drop(int table);
  /// True while the robot holds something (it believes).
  bool Holding() const { return !graph.Targets(EdgeKind::kHolds, robot).empty(); }
  /// Path length on the grid as it is now; infinity if unreachable.
  double PathLength(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    const PathPlanParams& params) const;
  /// Replans table_distance where stale.
  void RefreshTableDistances(const PathPlanParams& params);
  /// Adds table t's outline to the guard's segments.
  void GuardTable(const MapTable& t);
};

}  // namespace seekbench::planning
