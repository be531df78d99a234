#pragma once
/// The agent's updaters: the background work that turns observations into knowledge
/// (knowledge.h) and writes nothing else. The agent runs localization, the robot's node, the
/// base scan (grid and doors) and table finding on every tick before the executive; the
/// glimpses and the PLSA's learning run on the frames behaviours ask for.

#include <string>
#include <vector>

#include "core/types.h"
#include "perception/inspect.h"
#include "planning/behaviour.h"

namespace seekbench::planning {

/// Odometry corrected by scan matching against the map's walls and furniture (thesis ch. 3):
/// writes the pose estimate.
class Localizer {
 public:
  Pose2 Update(AgentContext& ctx, const Observation& obs);
  /// The robot was placed and its odometry restarted at its true pose: forget the correction.
  void Reset();

 private:
  Pose2 correction_;  // map <- odometry: estimate = correction o odometry
  double last_match_s_{-1e18};
};

/// The room node containing `p` (`*inside` true), else the nearest one (false); none without
/// rooms.
NodeId RoomNodeAt(const WorldModel& g, const Eigen::Vector2d& p, bool* inside = nullptr);

/// The robot's node: its pose and the room it is in (in a doorway, the last one).
void UpdateRobotNode(Knowledge& k, const Pose2& pose, double t);

/// The hold: while the robot holds an object, the finger pads' touch sensors. When neither pad
/// has touched it for hold_lost_s, the robot holds nothing and the knowledge says why
/// (Knowledge::slipped) and where the hand was when the pads lost it.
void WatchHold(Knowledge& k, const AgentParams& params, const robots::ShellyParams& robot,
               const Observation& obs, double t);

/// The base scan: its returns in the base frame, and (with laser_obstacles) the occupancy
/// grid's seen obstacles and free space, then the doors' state (door_blocked, door_open).
void SeeObstacles(AgentContext& ctx, const Observation& obs, const Pose2& pose);

/// Table finding, where the map lacks the tables: marks what an RGB-D frame shows above the base
/// laser's plane as obstacles, and searches it for tables, adding (or, seen better, growing)
/// them in the map, the grid and the graph; true if any was added.
bool FindTables(AgentContext& ctx, const Observation& obs, const Pose2& pose, double t);

/// The PLSA's learning (thesis ch. 4): a picture of `table` teaches the semantic memory if
/// attention had it in view and the table's last picture is learn_period_s old.
void Learn(AgentContext& ctx, int table, const perception::Inspection& view, double t);

/// The request's label as an index into the recognizer's labels; -1 if it knows no such label.
int TargetLabel(const AgentContext& ctx);

/// Adds one view of `table` (its inspection, from a camera at camera_W) to the table's
/// sightings for the current request: the clusters' calibrated posteriors to the tracks'
/// evidence, each cluster as a grasp target to its track. `close`: a view taken to inspect the
/// table (only those find the request), not a glimpse in passing.
TableSightings& See(AgentContext& ctx, int table, const perception::Inspection& view,
                    const Eigen::Vector3d& camera_W, bool close = true);

/// By elimination: the request was asked for, so it is on some table. Of the summed
/// P(request here) over every sighted table, the share of `table`'s best track.
double EliminationShare(const AgentContext& ctx, int table);

/// Once every table is searched: the visited table with the largest elimination share, if that
/// reaches the recognizer's `eliminate` threshold and it was not revisited yet, becomes a candidate
/// again and the belief (logged as a verify), to be visited once more (Inspect accepts its best
/// track then by that share). True if so. Never while a table is out of reach: the request may
/// stand there, and the share's premise fails.
bool ReviewByElimination(AgentContext& ctx, double t);

/// "P(label here) 73%, best cluster 71%, 2 views": the table's belief in the request.
std::string Belief(const AgentContext& ctx, const TableSightings& s);

/// Candidate tables other than `current` (unless learning) that the head camera sees from
/// `pose` and were not glimpsed within glimpse_period_s.
std::vector<int> GlimpseTables(const AgentContext& ctx, const Observation& obs, const Pose2& pose,
                               double t, int current);
/// Inspects the glimpsed tables in obs' frame, teaching the PLSA and (not while learning) adding
/// to their sightings. Where P(request on the table) reaches min_confidence, the table becomes
/// the belief (logged as a divert `while` doing something) and the knowledge's revision moves,
/// so that the executive replans. True if so.
bool Glimpse(AgentContext& ctx, const Observation& obs, const Pose2& pose, double t, int current,
             const std::string& while_doing);

}  // namespace seekbench::planning
