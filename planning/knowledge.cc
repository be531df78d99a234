#include "planning/knowledge.h"

#include <algorithm>
#include <stdexcept>

#include "planning/grasp_planner.h"
#include "planning/path_planner.h"
#include "planning/table_views.h"

namespace seekbench::planning {

Knowledge::Knowledge(PriorMap prior, const robots::ShellyParams& robot_params, const AgentParams& p)
    : map(std::move(prior)),
      grid(map,
           [&] {
             GridParams g = p.grid;
             g.robot_radius_m = robot_params.base_radius_m;
             return g;
           }()),
      graph(WorldModel::FromPriorMap(map, Pose2{})),
      carry_arm_rad(ArmReadyPose(robot_params)) {
  for (const auto& t : map.tables) table_nodes.push_back(*graph.Find("table_" + t.name));
  for (const auto& d : map.doors) door_nodes.push_back(*graph.Find(d.name));
  robot = *graph.Find("robot");
  sought = graph.AddNode(NodeKind::kObject, "sought");
  person = graph.AddNode(NodeKind::kPerson, "person");
  last_glimpse_s.assign(map.tables.size(), -std::numeric_limits<double>::infinity());
  last_learn_s = last_glimpse_s;
  memory = perception::SemanticMemory(nullptr, static_cast<int>(map.tables.size()),
                                      p.semantic_buffer_images);
  laser_segments = LaserMapSegments(map);
  guard_segments = laser_segments;
  for (const auto& t : map.tables) GuardTable(t);
  // A table with no free approach pose stays on the map, out of reach for good.
  for (const auto& t : map.tables) views.push_back(TableViews(map, grid, t, p.approach_distance_m));
  ResetReach();
  distances_stale = true;
  RefreshTableDistances(p.plan);
}

perception::TableRegion Knowledge::RegionOf(int table) const {
  const MapTable& m = map.tables[table];
  return perception::TableRegion::Of(m.pose, m.length_m, m.width_m, m.height_m);
}

int Knowledge::TableOf(NodeId id) const {
  const auto it = std::find(table_nodes.begin(), table_nodes.end(), id);
  return it == table_nodes.end() ? -1 : static_cast<int>(it - table_nodes.begin());
}

std::vector<int> Knowledge::Candidates() const {
  std::vector<int> out;
  for (int k = 0; k < static_cast<int>(table_nodes.size()); ++k) {
    const Node& n = graph.node(table_nodes[k]);
    if (!n.searched && !n.unreachable) out.push_back(k);
  }
  return out;
}

std::vector<std::string> Knowledge::Unreachable() const {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < table_nodes.size(); ++k) {
    if (graph.node(table_nodes[k]).unreachable) out.push_back(map.tables[k].name);
  }
  return out;
}

void Knowledge::ResetReach() {
  for (std::size_t i = 0; i < table_nodes.size(); ++i) {
    graph.mutable_node(table_nodes[i]).unreachable = views[i].empty();
  }
}

void Knowledge::Drop(int table) {
  graph.RemoveEdge(EdgeKind::kBelievedAt, sought, table_nodes[table]);
  Node& n = graph.mutable_node(table_nodes[table]);
  if (!n.searched) n.unreachable = true;
}

double Knowledge::PathLength(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                             const PathPlanParams& params) const {
  const PlanResult r = PlanPath(grid, a, b, params);
  return r.status == PlanStatus::kOk ? r.length_m : std::numeric_limits<double>::infinity();
}

void Knowledge::RefreshTableDistances(const PathPlanParams& params) {
  if (!distances_stale) return;
  const int n = static_cast<int>(views.size());
  table_distance.assign(n, std::vector<double>(n, 0.0));
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      table_distance[i][j] = table_distance[j][i] =
          views[i].empty() || views[j].empty()
              ? std::numeric_limits<double>::infinity()
              : PathLength(ApproachPose(i).position(), ApproachPose(j).position(), params);
    }
  }
  distances_stale = false;
}

void Knowledge::GuardTable(const MapTable& t) {
  const auto k = TableCorners(t);
  for (int i = 0; i < 4; ++i) guard_segments.emplace_back(k[i], k[(i + 1) % 4]);
}

}  // namespace seekbench::planning
