#pragma once
/// The agent's world model, in the spirit of the AGM graphs of the thesis (ch. 4 §3.1, ch. 1.3.4):
/// a typed multigraph whose nodes are the robot, rooms, doors, containers, objects and the
/// person to deliver to, and whose edges say `in`, `on`, `connects`, `sees`, `holds`,
/// `believed_at` and `at` (the robot stands at a container or the person to act on it). Nodes
/// carry metric attributes (pose, extent, confidence, a semantic vector). The agent's updaters
/// and behaviours write it (knowledge.h); the task planner reads it. It holds only what the
/// agent knows (the prior map, its own sightings), never the simulator's ground truth.

#include <Eigen/Core>
#include <compare>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "planning/prior_map.h"

namespace seekbench::planning {

enum class NodeKind { kRobot, kRoom, kDoor, kContainer, kObject, kPerson };
enum class EdgeKind { kIn, kOn, kConnects, kSees, kHolds, kBelievedAt, kAt };
const char* NodeKindName(NodeKind kind);
const char* EdgeKindName(EdgeKind kind);

/// A node's index in its WorldModel.
struct NodeId {
  int value{-1};
  bool valid() const { return value >= 0; }
  auto operator<=>(const NodeId&) const = default;
};

struct Node {
  NodeId id;
  NodeKind kind{NodeKind::kObject};
  std::string name;   // unique in the model
  std::string label;  // objects: the recognized label; rooms: the type; containers: the kind
  Eigen::Vector3d position_W{0, 0, 0};
  double yaw_rad{0};
  Eigen::Vector3d extent_m{0, 0, 0};
  double confidence{1.0};
  bool searched{false};         // containers: inspected without finding what was sought
  bool blocked{false};          // doors: the laser saw the opening closed
  bool unreachable{false};      // containers: given up as out of reach for the current request
  bool verified{false};         // objects: perception accepted it as what is sought
  std::vector<float> semantic;  // a semantic vector (the PLSA's), empty if none
  double stamp_s{0};            // sim time of the last update
};

struct Edge {
  EdgeKind kind;
  NodeId from, to;
  double confidence{1.0};
  double stamp_s{0};
};

class WorldModel {
 public:
  /// @throws std::invalid_argument if `name` is already taken.
  NodeId AddNode(NodeKind kind, const std::string& name);
  /// @throws std::out_of_range for an id not in the model.
  const Node& node(NodeId id) const;
  Node& mutable_node(NodeId id);
  std::optional<NodeId> Find(const std::string& name) const;
  std::vector<NodeId> Nodes(NodeKind kind) const;
  int num_nodes() const { return static_cast<int>(nodes_.size()); }

  /// Adds the edge, or updates its confidence and stamp if it exists.
  void SetEdge(EdgeKind kind, NodeId from, NodeId to, double confidence = 1.0, double stamp_s = 0);
  /// Removes the edge; false if there was none.
  bool RemoveEdge(EdgeKind kind, NodeId from, NodeId to);
  /// Removes every edge of `kind` leaving `from`.
  void RemoveEdgesFrom(EdgeKind kind, NodeId from);
  bool HasEdge(EdgeKind kind, NodeId from, NodeId to) const;
  /// Where edges of `kind` from `from` lead, and where those to `to` come from, in insertion order.
  std::vector<NodeId> Targets(EdgeKind kind, NodeId from) const;
  std::vector<NodeId> Sources(EdgeKind kind, NodeId to) const;
  const std::vector<Edge>& edges() const { return edges_; }

  /// The rooms joined to `room` through a door that is not blocked (`connects` edges).
  std::vector<NodeId> AdjacentRooms(NodeId room) const;
  /// The room a node is `in` (containers, the robot, the person), if any.
  std::optional<NodeId> RoomOf(NodeId id) const;

  /// A labelled object seen on a container: creates or updates the object node (named
  /// `label` + "@" + container name), its `on` edge and the robot's `sees` edge.
  NodeId Observe(const std::string& label, const Eigen::Vector3d& position_W, double confidence,
                 NodeId container, double stamp_s);

  /// The whole graph as JSON (nodes with attributes, edges by node name), deterministic.
  std::string ToJson() const;
  /// One line per node and per edge, for logs and timelines.
  std::string ToText() const;

  /// Rooms, doors (`connects` to both rooms) and containers (`in` their room) of the prior
  /// map, and the robot (`in` the room holding `robot_pose`, if any).
  static WorldModel FromPriorMap(const PriorMap& map, const Pose2& robot_pose);
  /// Adds table `t` as a container node "table_<name>", `in` the map's room t.room (rooms are
  /// nodes in the map's order) if any.
  NodeId AddTable(const MapTable& t, double stamp_s = 0);

 private:
  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
};

}  // namespace seekbench::planning
