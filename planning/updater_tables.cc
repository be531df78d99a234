// Table finding, where the prior map lacks the tables (`prior_map: rooms` or `none`): the tables
// an RGB-D frame shows, merged with those found before, added to the agent's knowledge.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/geometry2d.h"
#include "perception/cloud.h"
#include "perception/table_detection.h"
#include "planning/table_views.h"
#include "planning/updaters.h"

namespace seekbench::planning {

namespace {

// Whether the tops, grown by `gap_m`, overlap (a corner or the centre of one inside the other).
bool RectsTouch(const MapTable& a, const MapTable& b, double gap_m) {
  const auto inside = [gap_m](const MapTable& t, const Eigen::Vector2d& p) {
    return InRect(t.pose, t.length_m, t.width_m, p, gap_m);
  };
  if (inside(a, b.pose.position()) || inside(b, a.pose.position())) return true;
  for (const auto& p : TableCorners(b))
    if (inside(a, p)) return true;
  for (const auto& p : TableCorners(a))
    if (inside(b, p)) return true;
  return false;
}

// The smallest rectangle in a's heading holding both tops (a's name, room and height).
MapTable Union(const MapTable& a, const MapTable& b) {
  const double c = std::cos(a.pose.yaw_rad), s = std::sin(a.pose.yaw_rad);
  double u0 = 1e18, u1 = -1e18, v0 = 1e18, v1 = -1e18;
  for (const MapTable* t : {&a, &b}) {
    for (const auto& p : TableCorners(*t)) {
      const Eigen::Vector2d d = p - a.pose.position();
      const double u = c * d.x() + s * d.y(), v = -s * d.x() + c * d.y();
      u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    }
  }
  MapTable out = a;
  const double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
  out.pose.x_m += c * um - s * vm;
  out.pose.y_m += s * um + c * vm;
  out.length_m = u1 - u0;
  out.width_m = v1 - v0;
  if (out.width_m > out.length_m) {
    std::swap(out.length_m, out.width_m);
    out.pose.yaw_rad = WrapAngle(out.pose.yaw_rad + 0.5 * M_PI);
  }
  return out;
}

void GrowTable(AgentContext& ctx, int i, const MapTable& grown, double t) {
  Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  k.grid.AddObstacle(grown.pose, grown.length_m, grown.width_m);
  std::vector<Pose2> views = TableViews(k.map, k.grid, grown, p.approach_distance_m);
  if (views.empty()) return;  // keep what the robot can reach
  k.map.tables[i] = grown;
  k.views[i] = std::move(views);
  Node& n = k.graph.mutable_node(k.table_nodes[i]);
  n.position_W = Eigen::Vector3d(grown.pose.x_m, grown.pose.y_m, grown.height_m);
  n.yaw_rad = grown.pose.yaw_rad;
  n.extent_m = Eigen::Vector3d(grown.length_m, grown.width_m, grown.height_m);
  n.stamp_s = t;
  k.GuardTable(grown);
  k.distances_stale = true;
  std::ostringstream detail;
  detail.precision(3);
  detail << grown.name << " grown to " << grown.length_m << " x " << grown.width_m << " m";
  ctx.Log(t, EventType::kTableGrown, i, detail.str());
}

bool AddTable(AgentContext& ctx, const MapTable& table, double t) {
  Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  k.grid.AddObstacle(table.pose, table.length_m, table.width_m);  // a view or not, it is there
  std::vector<Pose2> views = TableViews(k.map, k.grid, table, p.approach_distance_m);
  if (views.empty()) return false;
  std::ostringstream detail;
  detail.precision(3);
  detail << table.name << " at (" << table.pose.x_m << ", " << table.pose.y_m << "), "
         << table.length_m << " x " << table.width_m << " m, " << table.height_m << " m high";
  const int index = static_cast<int>(k.map.tables.size());
  k.map.tables.push_back(table);
  k.views.push_back(std::move(views));
  k.last_glimpse_s.push_back(t);  // just seen
  k.last_learn_s.push_back(-std::numeric_limits<double>::infinity());
  k.memory.AddContainer();
  k.table_nodes.push_back(k.graph.AddTable(table, t));
  k.GuardTable(table);
  k.distances_stale = true;
  ++k.revision;
  ctx.Log(t, EventType::kTableFound, index, detail.str());
  return true;
}

}  // namespace

bool FindTables(AgentContext& ctx, const Observation& obs, const Pose2& pose, double t) {
  Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  k.last_detect_s = t;
  k.intrinsics = obs.rgbd->intrinsics;
  const Eigen::Isometry3d X_WC = pose.ToIsometry() * obs.rgbd->X_BC;
  const PointCloud cloud = perception::DepthToCloud(*obs.rgbd, X_WC, p.detect_cloud_stride);
  // What the laser passes under: points above its plane, off the robot itself.
  std::vector<Eigen::Vector2d> above, seen;
  const double z0 = ctx.X_BL.translation().z() + p.camera_obstacle_above_laser_m;
  const double self = ctx.robot.base_radius_m + p.camera_self_margin_m;
  const Eigen::Vector2d camera = X_WC.translation().head<2>();
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const auto& q = cloud.points[i];
    if (!q.allFinite()) continue;
    const Eigen::Vector2d xy = q.head<2>().cast<double>();
    const double d = (xy - pose.position()).norm();
    if (d >= p.camera_obstacle_range_m) continue;
    if (i % 4 == 0) seen.push_back(xy);
    if (q.z() >= z0 && q.z() <= p.camera_obstacle_max_z_m && d > self) above.push_back(xy);
  }
  k.grid.MarkSeen(camera, seen);
  if (k.grid.AddCameraObstacles(above)) ++k.grid_revision;
  // The map's walls crowd the height band with points RANSAC fits no top to (200 iterations
  // then miss a table standing among them): tables are searched in the rest.
  PointCloud off_walls;
  const double z_lo = p.table_detection.min_height_m - 0.02,
               z_hi = p.table_detection.max_height_m + 0.02;
  for (const auto& q : cloud.points) {
    if (!q.allFinite() || q.z() < z_lo || q.z() > z_hi) continue;
    const Eigen::Vector2d xy = q.head<2>().cast<double>();
    bool near_wall = false;
    for (const auto& [a, b] : k.laser_segments) {
      if ((ClosestPointOnSegment(xy, a, b) - xy).squaredNorm() <
          p.table_wall_margin_m * p.table_wall_margin_m) {
        near_wall = true;
        break;
      }
    }
    if (!near_wall) off_walls.points.push_back(q);
  }
  bool added = false;
  for (const perception::DetectedTable& d :
       perception::DetectTables(off_walls, p.table_detection)) {
    if (perception::AssociateTable(d, k.not_tables) >= 0) continue;
    MapTable table;
    table.pose = Pose2{d.center_W.x(), d.center_W.y(), d.yaw_rad};
    table.length_m = d.length_m;
    table.width_m = d.width_m;
    table.height_m = d.height_m;
    // Part of a table already found (objects on a top split its plane; a part was out of
    // view): that table grows to hold both.
    bool merged = false;
    for (int i = 0; i < static_cast<int>(k.map.tables.size()) && !merged; ++i) {
      const MapTable& m = k.map.tables[i];
      if (std::abs(m.height_m - table.height_m) > p.merge_height_m ||
          !RectsTouch(m, table, p.merge_gap_m))
        continue;
      const double own = m.length_m * m.width_m;
      const double skew = std::abs(std::remainder(table.pose.yaw_rad - m.pose.yaw_rad, 0.5 * M_PI));
      if (skew > p.merge_max_skew_rad) {
        // Rectangles at odd angles (a part's rectangle is not the top's) do not unite: the
        // larger view, seen whole, replaces the smaller.
        merged = true;
        if (d.area_m2 > 1.05 * own && RectsTouch(table, m, 0.0)) GrowTable(ctx, i, table, t);
        continue;
      }
      // Parts of one top overlap or abut: their union is hardly larger than both together.
      // Two tables side by side leave a gap the union would cover.
      const MapTable u = Union(m, table);
      const double area = u.length_m * u.width_m;
      if (area > p.max_merge_growth * (own + d.area_m2)) continue;
      merged = true;
      if (area > 1.05 * own) GrowTable(ctx, i, u, t);
    }
    if (merged) continue;
    // Too small may be a part seen at the image's edge: a later view decides.
    if (d.width_m < p.min_table_side_m || d.area_m2 < p.min_table_area_m2) continue;
    // A table's top stands on legs: the base laser's beams pass under it. Inside a solid block
    // (a sofa, a bed, a cabinet) they never do; a top not yet seen from below waits.
    int inside = 0, crossed = 0;
    const double c = std::cos(d.yaw_rad), s = std::sin(d.yaw_rad);
    const double step = k.grid.resolution();
    for (double a = -0.5 * d.length_m + 0.1; a <= 0.5 * d.length_m - 0.1; a += step) {
      for (double b = -0.5 * d.width_m + 0.1; b <= 0.5 * d.width_m - 0.1; b += step) {
        const Eigen::Vector2d q =
            d.center_W + a * Eigen::Vector2d(c, s) + b * Eigen::Vector2d(-s, c);
        ++inside;
        crossed += k.grid.LaserCrossed(k.grid.ToCell(q));
      }
    }
    if (inside == 0 || crossed < p.min_crossed_fraction * inside) continue;
    table.name = "found_" + std::to_string(k.map.tables.size());
    for (std::size_t i = 0; i < k.map.rooms.size(); ++i) {
      const MapRect& rr = k.map.rooms[i].rect;
      if (d.center_W.x() >= rr.x0_m && d.center_W.x() <= rr.x1_m && d.center_W.y() >= rr.y0_m &&
          d.center_W.y() <= rr.y1_m)
        table.room = static_cast<int>(i);
    }
    if (table.room < 0) {
      k.not_tables.push_back({d.center_W, d.yaw_rad, d.length_m, d.width_m, d.height_m});
      continue;
    }
    if (!AddTable(ctx, table, t)) continue;  // no view seen free yet: found again later
    added = true;
  }
  return added;
}

}  // namespace seekbench::planning
