#include "planning/updaters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "perception/attention.h"

namespace seekbench::planning {
namespace {

Pose2 Compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return Pose2{a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m,
               WrapAngle(a.yaw_rad + b.yaw_rad)};
}

// c such that Compose(c, b) == a.
Pose2 Between(const Pose2& a, const Pose2& b) {
  const double yaw = WrapAngle(a.yaw_rad - b.yaw_rad), c = std::cos(yaw), s = std::sin(yaw);
  return Pose2{a.x_m - (c * b.x_m - s * b.y_m), a.y_m - (s * b.x_m + c * b.y_m), yaw};
}

void UpdateDoors(AgentContext& ctx, double t) {
  Knowledge& k = ctx.k;
  for (std::size_t i = 0; i < k.map.doors.size(); ++i) {
    const MapDoor& d = k.map.doors[i];
    bool passable = false;
    for (double u = -0.5 * d.width_m; u <= 0.5 * d.width_m && !passable;
         u += 0.5 * k.grid.resolution()) {
      const Eigen::Vector2i c = k.grid.ToCell(d.center + u * d.axis);
      passable = k.grid.Free(c) || !k.grid.Known(c);  // not seen yet: believed open
    }
    Node& n = k.graph.mutable_node(k.door_nodes[i]);
    if (n.blocked == !passable) continue;
    n.blocked = !passable;
    n.stamp_s = t;
    k.distances_stale = true;
    ++k.revision;
    ctx.Log(t, passable ? EventType::kDoorOpen : EventType::kDoorBlocked, -1, d.name);
  }
}

}  // namespace

Pose2 Localizer::Update(AgentContext& ctx, const Observation& obs) {
  Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  k.estimate = Compose(correction_, obs.odometry);
  if (!p.localize || k.laser_segments.empty() || obs.base_scan.ranges_m.empty() ||
      obs.stamp_s - last_match_s_ < p.match_period_s) {
    return k.estimate;
  }
  last_match_s_ = obs.stamp_s;
  const ScanMatchResult r =
      MatchScan(obs.base_scan, ctx.X_BL, k.estimate, k.laser_segments, p.scan_match);
  if (r.ok && (r.pose.position() - k.estimate.position()).norm() <= p.max_jump_m) {
    correction_ = Between(r.pose, obs.odometry);
    k.estimate = r.pose;
  }
  return k.estimate;
}

void Localizer::Reset() {
  correction_ = Pose2{};
  last_match_s_ = -1e18;
}

void WatchHold(Knowledge& k, const AgentParams& params, const robots::ShellyParams& robot,
               const Observation& obs, double t) {
  const std::vector<NodeId> held = k.graph.Targets(EdgeKind::kHolds, k.robot);
  if (held.empty() || !k.slipped.empty() || k.letting_go) {
    k.hold_lost_since_s = -1.0;
    return;
  }
  const auto& touch = obs.joints.finger_touch_n;
  if (std::max(touch[0], touch[1]) >= params.min_touch_n) {
    k.hold_lost_since_s = -1.0;
    return;
  }
  if (k.hold_lost_since_s < 0) {
    k.hold_lost_since_s = t;
    Eigen::Vector3d hand_B = Eigen::Vector3d::Zero();
    if (!obs.joints.arm_rad.empty()) {
      hand_B =
          robots::ArmForwardKinematics(robot, robots::ArmQOf(obs.joints.arm_rad)).translation();
    }
    k.hold_lost_at_W = k.estimate.ToIsometry() * hand_B;
  }
  if (t - k.hold_lost_since_s < params.hold_lost_s - 1e-9) return;
  std::ostringstream why;
  why.precision(3);
  why << k.graph.node(held.front()).label << " left the hand (pads " << touch[0] << " and "
      << touch[1] << " N, fingers " << obs.joints.gripper_m << " m from the middle)";
  k.slipped = why.str();
  k.graph.RemoveEdgesFrom(EdgeKind::kHolds, k.robot);
}

NodeId RoomNodeAt(const WorldModel& g, const Eigen::Vector2d& p, bool* inside) {
  NodeId nearest;
  double nearest_d = std::numeric_limits<double>::infinity();
  for (NodeId room : g.Nodes(NodeKind::kRoom)) {
    const Node& r = g.node(room);
    const double dx = std::max(0.0, std::abs(p.x() - r.position_W.x()) - 0.5 * r.extent_m.x());
    const double dy = std::max(0.0, std::abs(p.y() - r.position_W.y()) - 0.5 * r.extent_m.y());
    if (dx == 0.0 && dy == 0.0) {
      if (inside) *inside = true;
      return room;
    }
    if (std::hypot(dx, dy) < nearest_d) nearest_d = std::hypot(dx, dy), nearest = room;
  }
  if (inside) *inside = false;
  return nearest;
}

void UpdateRobotNode(Knowledge& k, const Pose2& pose, double t) {
  WorldModel& g = k.graph;
  Node& n = g.mutable_node(k.robot);
  n.position_W = Eigen::Vector3d(pose.x_m, pose.y_m, 0);
  n.yaw_rad = pose.yaw_rad;
  n.stamp_s = t;
  // The room the robot is in; in a doorway it stays in the last one (or, at first, the
  // nearest one).
  bool inside = false;
  NodeId in = RoomNodeAt(g, pose.position(), &inside);
  if (!inside && g.RoomOf(k.robot)) in = NodeId{};
  if (in.valid() && !g.HasEdge(EdgeKind::kIn, k.robot, in)) {
    g.RemoveEdgesFrom(EdgeKind::kIn, k.robot);
    g.SetEdge(EdgeKind::kIn, k.robot, in, 1.0, t);
  }
}

void SeeObstacles(AgentContext& ctx, const Observation& obs, const Pose2& pose) {
  Knowledge& k = ctx.k;
  const LaserScan& scan = obs.base_scan;
  if (scan.ranges_m.empty()) return;
  k.scan_B.clear();
  std::vector<Eigen::Vector2d> ends_W;
  std::vector<std::uint8_t> hit;
  const Eigen::Isometry3d X_WL = pose.ToIsometry() * ctx.X_BL;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r < 0.05) continue;
    const double a = scan.angle_min_rad + i * scan.angle_increment_rad;
    const bool is_hit = r < scan.range_max_m;
    const double range = std::min(r, scan.range_max_m);
    const Eigen::Vector3d p_L(range * std::cos(a), range * std::sin(a), 0);
    if (is_hit) k.scan_B.push_back((ctx.X_BL * p_L).head<2>());
    ends_W.push_back((X_WL * p_L).head<2>());
    hit.push_back(is_hit);
  }
  if (!ctx.params.laser_obstacles) return;
  k.scanned = true;
  if (!k.grid.IntegrateScan(X_WL.translation().head<2>(), ends_W, hit)) return;
  ++k.grid_revision;
  UpdateDoors(ctx, obs.stamp_s);
}

void Learn(AgentContext& ctx, int table, const perception::Inspection& view, double t) {
  Knowledge& k = ctx.k;
  if (!ctx.learning && !ctx.params.keep_learning) return;
  // Cognitive attention: the table in view (most of its contour, close enough), at most one
  // picture per table every learn_period_s.
  if (!view.attention.in_view || t - k.last_learn_s[table] < ctx.params.learn_period_s - 1e-9)
    return;
  k.last_learn_s[table] = t;
  perception::LabelledImage image;
  image.stamp_s = t;
  for (const auto& r : view.recognitions) {
    if (r.label == perception::kUnknownLabel || r.top_k.empty()) continue;
    image.objects.push_back(r.top_k);
  }
  k.memory.Add(table, image);
  k.learned.emplace_back(table, std::move(image));
}

std::vector<int> GlimpseTables(const AgentContext& ctx, const Observation& obs, const Pose2& pose,
                               double t, int current) {
  const Knowledge& k = ctx.k;
  std::vector<int> out;
  if (!k.intrinsics) return out;  // no frame seen yet: the camera's resolution is unknown
  const Eigen::Isometry3d X_WC =
      pose.ToIsometry() *
      robots::HeadCameraInBase(ctx.robot, obs.joints.head_pan_rad, obs.joints.head_tilt_rad);
  for (int i : k.Candidates()) {
    if ((i == current && !ctx.learning) || t - k.last_glimpse_s[i] < ctx.params.glimpse_period_s)
      continue;
    if (perception::AttendTable(k.RegionOf(i), *k.intrinsics, X_WC, ctx.params.inspect.attention)
            .in_view)
      out.push_back(i);
  }
  return out;
}

int TargetLabel(const AgentContext& ctx) { return ctx.recognizer.LabelIndex(ctx.k.request.label); }

TableSightings& See(AgentContext& ctx, int table, const perception::Inspection& view,
                    const Eigen::Vector3d& camera_W, bool close) {
  Knowledge& k = ctx.k;
  const perception::VerificationThresholds& v = ctx.recognizer.calibration().verification;
  while (k.sightings.size() <= static_cast<std::size_t>(table)) {
    k.sightings.push_back(
        {perception::TableEvidence(static_cast<int>(ctx.recognizer.labels().size()), v.associate_m),
         {}});
  }
  TableSightings& s = k.sightings[table];
  const auto& objects = view.segmentation.objects;
  std::vector<Eigen::Vector3d> centroids;
  for (const auto& o : objects) centroids.push_back(o.centroid_W);
  const std::vector<int> track_of = s.evidence.AddView(
      perception::EvidenceOf(centroids, view.recognitions, ctx.recognizer), close);
  s.objects.resize(s.evidence.tracks().size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    s.objects[track_of[i]] = GraspTarget::Of(objects[i], view.segmentation.plane_height_m, camera_W,
                                             ctx.params.grasp.voxel_m);
  }
  return s;
}

std::string Belief(const AgentContext& ctx, const TableSightings& s) {
  const int target = TargetLabel(ctx);
  const int best = s.evidence.BestTrack(target);
  std::ostringstream out;
  out << "P(" << ctx.k.request.label << " here) "
      << std::lround(100 * s.evidence.OnTableProbability(target)) << "%, best cluster "
      << (best < 0 ? 0 : std::lround(100 * s.evidence.TargetProbability(best, target))) << "%, "
      << s.evidence.views() << (s.evidence.views() == 1 ? " view" : " views");
  return out.str();
}

double EliminationShare(const AgentContext& ctx, int table) {
  const int target = TargetLabel(ctx);
  const auto& all = ctx.k.sightings;
  if (target < 0 || table < 0 || table >= static_cast<int>(all.size())) return 0.0;
  double sum = 0;
  for (const TableSightings& s : all) sum += s.evidence.OnTableProbability(target);
  const perception::TableEvidence& e = all[table].evidence;
  const int best = e.BestTrack(target);
  return best < 0 || sum <= 0 ? 0.0 : e.TargetProbability(best, target) / sum;
}

bool ReviewByElimination(AgentContext& ctx, double t) {
  Knowledge& k = ctx.k;
  for (NodeId table : k.table_nodes) {
    if (k.graph.node(table).unreachable) return false;
  }
  int pick = -1;
  double pick_share = 0;
  for (int i = 0; i < static_cast<int>(k.sightings.size()); ++i) {
    const TableSightings& s = k.sightings[i];
    if (!s.visited || s.revisit || k.graph.node(k.table_nodes[i]).unreachable) continue;
    const double share = EliminationShare(ctx, i);
    if (share > pick_share) pick_share = share, pick = i;
  }
  if (pick < 0 || pick_share < ctx.recognizer.calibration().verification.eliminate) return false;
  k.sightings[pick].revisit = true;
  k.graph.mutable_node(k.table_nodes[pick]).searched = false;
  k.graph.RemoveEdgesFrom(EdgeKind::kBelievedAt, k.sought);
  k.graph.SetEdge(EdgeKind::kBelievedAt, k.sought, k.table_nodes[pick], pick_share, t);
  ++k.revision;
  ctx.Log(t, EventType::kVerify, pick,
          "every table searched: by elimination " + std::to_string(std::lround(100 * pick_share)) +
              "% of the belief in " + k.request.label + " is here (" +
              Belief(ctx, k.sightings[pick]) + "): looking again");
  return true;
}

bool Glimpse(AgentContext& ctx, const Observation& obs, const Pose2& pose, double t, int current,
             const std::string& while_doing) {
  Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  k.intrinsics = obs.rgbd->intrinsics;
  const Eigen::Isometry3d X_WC = pose.ToIsometry() * obs.rgbd->X_BC;
  const int target = TargetLabel(ctx);
  std::optional<std::pair<double, int>> seen;  // (P(request here), table)
  for (int i : k.Candidates()) {
    if ((i == current && !ctx.learning) || t - k.last_glimpse_s[i] < p.glimpse_period_s) continue;
    const perception::TableRegion region = k.RegionOf(i);
    if (!perception::AttendTable(region, *k.intrinsics, X_WC, p.inspect.attention).in_view)
      continue;
    k.last_glimpse_s[i] = t;
    const perception::Inspection v = ctx.See(*obs.rgbd, X_WC, region, p.inspect);
    Learn(ctx, i, v, t);
    std::ostringstream labels;
    labels << v.segmentation.objects.size() << " objects:";
    for (const perception::Recognition& r : v.recognitions)
      labels << " " << r.label << "(" << std::lround(100 * r.confidence) << "%)";
    if (!ctx.learning) {
      const TableSightings& s = See(ctx, i, v, X_WC.translation(), false);
      labels << "; " << Belief(ctx, s);
      const double here = s.evidence.OnTableProbability(target);
      if (here >= p.min_confidence && (!seen || here > seen->first)) seen = std::make_pair(here, i);
    }
    ctx.Log(t, EventType::kGlimpse, i, labels.str());
  }
  if (!seen) return false;
  // The table where the request was seen is where the object is believed now.
  ctx.Log(t, EventType::kDivert, seen->second,
          "saw " + k.request.label + " (" + std::to_string(std::lround(100 * seen->first)) +
              "% here) while " + while_doing);
  k.graph.RemoveEdgesFrom(EdgeKind::kBelievedAt, k.sought);
  k.graph.SetEdge(EdgeKind::kBelievedAt, k.sought, k.table_nodes[seen->second], seen->first, t);
  ++k.revision;
  return true;
}

}  // namespace seekbench::planning
