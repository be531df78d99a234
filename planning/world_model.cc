#include "planning/world_model.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/json.h"

namespace seekbench::planning {
namespace {

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", x);
  return buf;
}

}  // namespace

const char* NodeKindName(NodeKind kind) {
  switch (kind) {
    case NodeKind::kRobot:
      return "robot";
    case NodeKind::kRoom:
      return "room";
    case NodeKind::kDoor:
      return "door";
    case NodeKind::kContainer:
      return "container";
    case NodeKind::kObject:
      return "object";
    case NodeKind::kPerson:
      return "person";
  }
  return "?";
}

const char* EdgeKindName(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::kIn:
      return "in";
    case EdgeKind::kOn:
      return "on";
    case EdgeKind::kConnects:
      return "connects";
    case EdgeKind::kSees:
      return "sees";
    case EdgeKind::kHolds:
      return "holds";
    case EdgeKind::kBelievedAt:
      return "believed_at";
    case EdgeKind::kAt:
      return "at";
  }
  return "?";
}

NodeId WorldModel::AddNode(NodeKind kind, const std::string& name) {
  if (Find(name)) throw std::invalid_argument("world model: node '" + name + "' exists already");
  Node n;
  n.id = NodeId{static_cast<int>(nodes_.size())};
  n.kind = kind;
  n.name = name;
  nodes_.push_back(n);
  return n.id;
}

const Node& WorldModel::node(NodeId id) const {
  if (id.value < 0 || id.value >= num_nodes()) {
    throw std::out_of_range("world model: no node " + std::to_string(id.value));
  }
  return nodes_[id.value];
}

Node& WorldModel::mutable_node(NodeId id) { return const_cast<Node&>(node(id)); }

std::optional<NodeId> WorldModel::Find(const std::string& name) const {
  for (const auto& n : nodes_) {
    if (n.name == name) return n.id;
  }
  return std::nullopt;
}

std::vector<NodeId> WorldModel::Nodes(NodeKind kind) const {
  std::vector<NodeId> out;
  for (const auto& n : nodes_) {
    if (n.kind == kind) out.push_back(n.id);
  }
  return out;
}

void WorldModel::SetEdge(EdgeKind kind, NodeId from, NodeId to, double confidence, double stamp_s) {
  node(from);
  node(to);
  for (auto& e : edges_) {
    if (e.kind == kind && e.from == from && e.to == to) {
      e.confidence = confidence;
      e.stamp_s = stamp_s;
      return;
    }
  }
  edges_.push_back(Edge{kind, from, to, confidence, stamp_s});
}

bool WorldModel::RemoveEdge(EdgeKind kind, NodeId from, NodeId to) {
  const auto it = std::find_if(edges_.begin(), edges_.end(), [&](const Edge& e) {
    return e.kind == kind && e.from == from && e.to == to;
  });
  if (it == edges_.end()) return false;
  edges_.erase(it);
  return true;
}

void WorldModel::RemoveEdgesFrom(EdgeKind kind, NodeId from) {
  edges_.erase(std::remove_if(edges_.begin(), edges_.end(),
                              [&](const Edge& e) { return e.kind == kind && e.from == from; }),
               edges_.end());
}

bool WorldModel::HasEdge(EdgeKind kind, NodeId from, NodeId to) const {
  return std::any_of(edges_.begin(), edges_.end(),
                     [&](const Edge& e) { return e.kind == kind && e.from == from && e.to == to; });
}

std::vector<NodeId> WorldModel::Targets(EdgeKind kind, NodeId from) const {
  std::vector<NodeId> out;
  for (const auto& e : edges_) {
    if (e.kind == kind && e.from == from) out.push_back(e.to);
  }
  return out;
}

std::vector<NodeId> WorldModel::Sources(EdgeKind kind, NodeId to) const {
  std::vector<NodeId> out;
  for (const auto& e : edges_) {
    if (e.kind == kind && e.to == to) out.push_back(e.from);
  }
  return out;
}

std::vector<NodeId> WorldModel::AdjacentRooms(NodeId room) const {
  std::vector<NodeId> out;
  for (NodeId door : Sources(EdgeKind::kConnects, room)) {
    if (node(door).blocked) continue;
    for (NodeId other : Targets(EdgeKind::kConnects, door)) {
      if (other != room && std::find(out.begin(), out.end(), other) == out.end()) {
        out.push_back(other);
      }
    }
  }
  return out;
}

std::optional<NodeId> WorldModel::RoomOf(NodeId id) const {
  for (NodeId r : Targets(EdgeKind::kIn, id)) {
    if (node(r).kind == NodeKind::kRoom) return r;
  }
  return std::nullopt;
}

NodeId WorldModel::Observe(const std::string& label, const Eigen::Vector3d& position_W,
                           double confidence, NodeId container, double stamp_s) {
  const std::string name = label + "@" + node(container).name;
  const NodeId id = Find(name).value_or(NodeId{});
  const NodeId obj = id.valid() ? id : AddNode(NodeKind::kObject, name);
  Node& n = mutable_node(obj);
  n.label = label;
  n.position_W = position_W;
  n.confidence = confidence;
  n.stamp_s = stamp_s;
  SetEdge(EdgeKind::kOn, obj, container, confidence, stamp_s);
  for (NodeId robot : Nodes(NodeKind::kRobot)) {
    SetEdge(EdgeKind::kSees, robot, obj, confidence, stamp_s);
  }
  return obj;
}

std::string WorldModel::ToJson() const {
  Json nodes = Json::array();
  for (const Node& n : nodes_) {
    Json j;
    j["name"] = n.name;
    j["kind"] = NodeKindName(n.kind);
    j["label"] = n.label;
    j["position_W"] = {n.position_W.x(), n.position_W.y(), n.position_W.z()};
    j["yaw_rad"] = n.yaw_rad;
    j["extent_m"] = {n.extent_m.x(), n.extent_m.y(), n.extent_m.z()};
    j["confidence"] = n.confidence;
    j["searched"] = n.searched;
    j["blocked"] = n.blocked;
    j["unreachable"] = n.unreachable;
    j["verified"] = n.verified;
    j["semantic_dims"] = n.semantic.size();
    j["stamp_s"] = n.stamp_s;
    nodes.push_back(std::move(j));
  }
  Json edges = Json::array();
  for (const Edge& e : edges_) {
    Json j;
    j["kind"] = EdgeKindName(e.kind);
    j["from"] = node(e.from).name;
    j["to"] = node(e.to).name;
    j["confidence"] = e.confidence;
    j["stamp_s"] = e.stamp_s;
    edges.push_back(std::move(j));
  }
  Json j;
  j["nodes"] = std::move(nodes);
  j["edges"] = std::move(edges);
  return DumpJson(j);
}

std::string WorldModel::ToText() const {
  std::ostringstream os;
  for (const Node& n : nodes_) {
    os << NodeKindName(n.kind) << " " << n.name;
    if (!n.label.empty()) os << " (" << n.label << ")";
    if (n.searched) os << " searched";
    if (n.blocked) os << " blocked";
    if (n.unreachable) os << " unreachable";
    if (n.verified) os << " verified";
    os << "\n";
  }
  for (const Edge& e : edges_) {
    os << "  " << node(e.from).name << " -" << EdgeKindName(e.kind) << "-> " << node(e.to).name
       << " (" << Num(e.confidence) << ")\n";
  }
  return os.str();
}

NodeId WorldModel::AddTable(const MapTable& t, double stamp_s) {
  const NodeId id = AddNode(NodeKind::kContainer, "table_" + t.name);
  Node& n = mutable_node(id);
  n.label = "table";
  n.position_W = Eigen::Vector3d(t.pose.x_m, t.pose.y_m, t.height_m);
  n.yaw_rad = t.pose.yaw_rad;
  n.extent_m = Eigen::Vector3d(t.length_m, t.width_m, t.height_m);
  n.stamp_s = stamp_s;
  const std::vector<NodeId> rooms = Nodes(NodeKind::kRoom);
  if (t.room >= 0 && t.room < static_cast<int>(rooms.size()))
    SetEdge(EdgeKind::kIn, id, rooms[t.room], 1.0, stamp_s);
  return id;
}

WorldModel WorldModel::FromPriorMap(const PriorMap& map, const Pose2& robot_pose) {
  WorldModel wm;
  std::vector<NodeId> rooms;
  for (const auto& r : map.rooms) {
    const NodeId id = wm.AddNode(NodeKind::kRoom, r.name);
    Node& n = wm.mutable_node(id);
    n.label = r.type;
    n.position_W =
        Eigen::Vector3d(0.5 * (r.rect.x0_m + r.rect.x1_m), 0.5 * (r.rect.y0_m + r.rect.y1_m), 0);
    n.extent_m = Eigen::Vector3d(r.rect.x1_m - r.rect.x0_m, r.rect.y1_m - r.rect.y0_m, 0);
    rooms.push_back(id);
  }
  const auto room = [&](int i) { return i >= 0 && i < static_cast<int>(rooms.size()); };
  for (const auto& d : map.doors) {
    const NodeId id = wm.AddNode(NodeKind::kDoor, d.name);
    Node& n = wm.mutable_node(id);
    n.position_W = Eigen::Vector3d(d.center.x(), d.center.y(), 0);
    n.extent_m = Eigen::Vector3d(d.width_m, 0, 0);
    for (int r : {d.room_a, d.room_b}) {
      if (room(r)) {
        wm.SetEdge(EdgeKind::kConnects, id, rooms[r]);
        wm.SetEdge(EdgeKind::kConnects, rooms[r], id);
      }
    }
  }
  for (const auto& t : map.tables) wm.AddTable(t);
  const NodeId robot = wm.AddNode(NodeKind::kRobot, "robot");
  wm.mutable_node(robot).position_W = Eigen::Vector3d(robot_pose.x_m, robot_pose.y_m, 0);
  wm.mutable_node(robot).yaw_rad = robot_pose.yaw_rad;
  for (std::size_t i = 0; i < map.rooms.size(); ++i) {
    const MapRect& r = map.rooms[i].rect;
    if (robot_pose.x_m >= r.x0_m && robot_pose.x_m <= r.x1_m && robot_pose.y_m >= r.y0_m &&
        robot_pose.y_m <= r.y1_m) {
      wm.SetEdge(EdgeKind::kIn, robot, rooms[i]);
      break;
    }
  }
  return wm;
}

}  // namespace seekbench::planning
