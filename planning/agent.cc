#include "planning/agent.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/geometry2d.h"
#include "perception/cloud.h"
#include "planning/table_views.h"
#include "planning/task_planner.h"

namespace seekbench::planning {

Agent::Agent(PriorMap map, robots::ShellyParams robot, perception::Recognizer recognizer,
             std::unique_ptr<SearchPolicy> policy, AgentParams params, Rng rng)
    : map_(std::move(map)),
      robot_(robot),
      recognizer_(std::move(recognizer)),
      policy_(std::move(policy)),
      p_(params),
      rng_(rng),
      grid_(map_,
            [&] {
              GridParams g = params.grid;
              g.robot_radius_m = robot.base_radius_m;
              return g;
            }()),
      follower_(params.follower),
      world_(WorldModel::FromPriorMap(map_, Pose2{})) {
  for (const auto& t : map_.tables) table_nodes_.push_back(*world_.Find("table_" + t.name));
  last_glimpse_s_.assign(map_.tables.size(), -std::numeric_limits<double>::infinity());
  last_learn_s_ = last_glimpse_s_;
  wander_rng_ = rng_.Child("wander");
  memory_ = perception::SemanticMemory(nullptr, static_cast<int>(map_.tables.size()),
                                       p_.semantic_buffer_images);
  robot_node_ = *world_.Find("robot");
  laser_segments_ = LaserMapSegments(map_);
  guard_segments_ = laser_segments_;
  for (const auto& t : map_.tables) GuardTable(t);
  X_BL_ = robots::BaseLaserInBase(robot_);
  sought_node_ = world_.AddNode(NodeKind::kObject, "sought");
  person_node_ = world_.AddNode(NodeKind::kPerson, "person");
  for (const auto& d : map_.doors) door_nodes_.push_back(*world_.Find(d.name));
  for (const auto& t : map_.tables) {
    views_.push_back(TableViews(map_, grid_, t, p_.approach_distance_m));
    if (views_.back().empty()) {
      throw std::runtime_error("table " + t.name + " has no free approach pose on the prior map");
    }
  }
  UpdateTableDistances();
}

void Agent::GuardTable(const MapTable& t) {
  const auto k = TableCorners(t);
  for (int i = 0; i < 4; ++i) guard_segments_.emplace_back(k[i], k[(i + 1) % 4]);
}

void Agent::UpdateTableDistances() {
  const int n = static_cast<int>(views_.size());
  table_distance_.assign(n, std::vector<double>(n, 0.0));
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      table_distance_[i][j] = table_distance_[j][i] =
          PathLength(ApproachPose(i).position(), ApproachPose(j).position());
    }
  }
  distances_stale_ = false;
}

bool Agent::DriveToView(const Pose2& pose, double t, const std::string& why) {
  return DriveTo(views_[current_][view_], Goal::kView, pose, t, why);
}

bool Agent::DriveTo(const Pose2& goal, Goal purpose, const Pose2& pose, double t,
                    const std::string& why) {
  const bool replan = !why.empty();
  const PlanResult plan = PlanPath(grid_, pose.position(), goal.position(), p_.plan);
  if (plan.status != PlanStatus::kOk) {
    Log(t, "unreachable", current_,
        (replan ? why + "; replanning: " : std::string()) + PlanStatusName(plan.status));
    return false;
  }
  if (replan) {
    std::ostringstream detail;
    detail.precision(3);
    detail << why << "; new path " << plan.length_m << " m";
    Log(t, "replan", current_, detail.str());
  }
  replans_ = recoveries_ = 0;
  goal_ = purpose;
  drive_goal_ = goal;
  follower_.SetPath(plan.waypoints, goal.yaw_rad);
  nav_budget_s_ = p_.nav_timeout_factor * (plan.length_m / p_.follower.max_speed_mps + 5.0);
  phase_start_s_ = t;
  progress_anchor_ = pose.position();
  progress_anchor_s_ = t;
  phase_ = Phase::kNavigate;
  head_pan_ = 0.0;
  head_tilt_ = 0.35;
  std::ostringstream detail;
  detail << "path " << plan.length_m << " m";
  if (!replan && purpose != Goal::kExplore) {  // Explore logs its own
    Log(t,
        purpose == Goal::kGrasp || purpose == Goal::kGraspFinal ? "grasp_approach"
        : purpose == Goal::kPerson                              ? "go_to_person"
        : state_ == QueryState::kLearning                       ? "wander"
        : view_ == 0                                            ? "choose"
                                                                : "second_view",
        purpose == Goal::kPerson ? -1 : current_, detail.str());
  }
  return true;
}

double Agent::PathLength(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const PlanResult r = PlanPath(grid_, a, b, p_.plan);
  return r.status == PlanStatus::kOk ? r.length_m : std::numeric_limits<double>::infinity();
}

void Agent::Log(double t, const std::string& type, int table, const std::string& detail,
                const Eigen::Vector3d& p) {
  events_.push_back(AgentEvent{t, type, table, detail, p});
}

void Agent::UpdateRobotNode(const Pose2& pose, double t) {
  Node& n = world_.mutable_node(robot_node_);
  n.position_W = Eigen::Vector3d(pose.x_m, pose.y_m, 0);
  n.yaw_rad = pose.yaw_rad;
  n.stamp_s = t;
  // The room the robot is in; in a doorway it stays in the last one (or, at first, the
  // nearest one).
  NodeId in, nearest;
  double nearest_d = std::numeric_limits<double>::infinity();
  for (NodeId room : world_.Nodes(NodeKind::kRoom)) {
    const Node& r = world_.node(room);
    const double dx = std::max(0.0, std::abs(pose.x_m - r.position_W.x()) - 0.5 * r.extent_m.x());
    const double dy = std::max(0.0, std::abs(pose.y_m - r.position_W.y()) - 0.5 * r.extent_m.y());
    if (dx == 0.0 && dy == 0.0) {
      in = room;
      break;
    }
    if (std::hypot(dx, dy) < nearest_d) nearest_d = std::hypot(dx, dy), nearest = room;
  }
  if (!in.valid() && !world_.RoomOf(robot_node_)) in = nearest;
  if (in.valid() && !world_.HasEdge(EdgeKind::kIn, robot_node_, in)) {
    world_.RemoveEdgesFrom(EdgeKind::kIn, robot_node_);
    world_.SetEdge(EdgeKind::kIn, robot_node_, in, 1.0, t);
  }
}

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

}  // namespace

Pose2 Agent::Localize(const Observation& obs) {
  estimate_ = Compose(correction_, obs.odometry);
  if (!p_.localize || laser_segments_.empty() || obs.base_scan.ranges_m.empty() ||
      obs.stamp_s - last_match_s_ < p_.match_period_s) {
    return estimate_;
  }
  last_match_s_ = obs.stamp_s;
  const ScanMatchResult r =
      MatchScan(obs.base_scan, X_BL_, estimate_, laser_segments_, p_.scan_match);
  if (r.ok && (r.pose.position() - estimate_.position()).norm() <= p_.max_jump_m) {
    correction_ = Between(r.pose, obs.odometry);
    estimate_ = r.pose;
  }
  return estimate_;
}

void Agent::ResetLocalization() {
  correction_ = Pose2{};
  last_match_s_ = -1e18;
}

void Agent::StartQuery(const std::string& request, double stamp_s) {
  const std::string query = ResolveRequest(request, stamp_s);
  query_ = query;
  // A new query: the sought object is this label, believed nowhere yet; tables not searched.
  world_.mutable_node(sought_node_).label = query;
  world_.RemoveEdgesFrom(EdgeKind::kBelievedAt, sought_node_);
  for (NodeId t : table_nodes_) world_.mutable_node(t).searched = false;
  if (!p_.remember_sightings) {
    for (NodeId o : world_.Nodes(NodeKind::kObject)) world_.RemoveEdgesFrom(EdgeKind::kOn, o);
  }
  // Whoever asked stands by the robot; it is placed on the query's first tick.
  place_person_ = true;
  unreachable_.clear();
  found_target_.reset();
  found_node_ = NodeId{};
  holding_ = handing_over_ = false;
  world_.RemoveEdgesFrom(EdgeKind::kHolds, robot_node_);
  failure_.clear();
  goal_ = Goal::kView;
  state_ = QueryState::kSearching;
  phase_ = Phase::kChoose;
  unvisited_.clear();
  for (int i = 0; i < static_cast<int>(map_.tables.size()); ++i) unvisited_.push_back(i);
  current_ = -1;
  glimpse_pending_ = false;
  follower_.Stop();
  last_stamp_s_ = stamp_s;
}

Command Agent::Hold() const {
  Command cmd;
  cmd.head_pan_rad = head_pan_;
  cmd.head_tilt_rad = head_tilt_;
  SetArm(&cmd);
  return cmd;
}

Command Agent::Step(const Observation& obs) {
  const double t = obs.stamp_s;
  const double dt = std::max(1e-3, t - last_stamp_s_);
  last_stamp_s_ = t;
  if (state_ == QueryState::kLearning && t >= learn_until_s_) {
    follower_.Stop();
    state_ = QueryState::kIdle;
    std::ostringstream detail;
    detail << learned_.size() << " pictures; per table:";
    for (int k = 0; k < memory_.containers(); ++k)
      detail << " " << map_.tables[k].name << " " << memory_.Images(k).size();
    Log(t, "passive_done", -1, detail.str());
  }
  const bool learning = state_ == QueryState::kLearning;
  if (state_ != QueryState::kSearching && !learning) return Hold();
  const Pose2 pose = Localize(obs);
  UpdateRobotNode(pose, t);
  if (place_person_ && !learning) {
    place_person_ = false;
    Node& person = world_.mutable_node(person_node_);
    person.position_W = Eigen::Vector3d(pose.x_m, pose.y_m, 0);
    person.stamp_s = t;
    world_.RemoveEdgesFrom(EdgeKind::kIn, person_node_);
    world_.SetEdge(EdgeKind::kIn, person_node_, *world_.RoomOf(robot_node_), 1.0, t);
  }
  if (!map_.complete) grid_.MarkKnown(pose.position(), robot_.base_radius_m);
  SeeObstacles(obs, pose);
  if (state_ != QueryState::kSearching && !learning) return Hold();
  bool new_table = false;
  if (detect_pending_) {
    detect_pending_ = false;  // the frame asked for comes with this tick, or never
    if (obs.rgbd) new_table = DetectNewTables(obs, pose, t);
  }
  switch (phase_) {
    case Phase::kChoose: {
      if (!Decide(pose, t)) return Hold();
      [[fallthrough]];
    }
    case Phase::kNavigate: {
      // Cautious where the laser sees something close to the footprint ahead (in the half
      // plane the base last moved toward).
      bool near = false;
      const double speed = last_v_B_.norm();
      for (const auto& q : scan_B_) {
        const double d = q.norm();
        near = near || (d - robot_.base_radius_m < p_.cautious_distance_m &&
                        (speed < 0.05 || q.dot(last_v_B_) > 0.0));
      }
      follower_.SetCautious(near);
      const bool searching = goal_ == Goal::kView || goal_ == Goal::kExplore;
      const bool look = (searching && p_.glimpses) || learning;  // glimpse at tables in view
      if (new_table && goal_ == Goal::kExplore) {
        follower_.Stop();  // a table to inspect: choose again
        phase_ = Phase::kChoose;
        return Hold();
      }
      if (phase_ != Phase::kNavigate) return Hold();  // the frame blocked the path
      if (goal_ == Goal::kExplore &&
          !NearFrontier(grid_, drive_goal_.position(), p_.frontier.reach_m + 0.05)) {
        follower_.Stop();  // explored before the robot got there
        phase_ = Phase::kChoose;
        return Hold();
      }
      if (look && obs.rgbd && glimpse_pending_) {
        glimpse_pending_ = false;
        if (Glimpse(obs, pose, t)) return Hold();  // diverted
      }
      Command cmd = Guard(follower_.Update(pose, dt));
      last_v_B_ = Eigen::Vector2d(cmd.vx_mps, cmd.vy_mps);
      cmd.head_pan_rad = head_pan_;
      cmd.head_tilt_rad = head_tilt_;
      SetArm(&cmd);
      if (look && !glimpse_pending_ && !GlimpseTables(obs, pose, t).empty()) {
        cmd.request_rgbd = true;
        glimpse_pending_ = true;
      }
      if (searching && !map_.complete && !detect_pending_ &&
          t - last_detect_s_ >= p_.detect_period_s) {
        cmd.request_rgbd = true;
        detect_pending_ = true;
      }
      if (follower_.arrived()) {
        glimpse_pending_ = detect_pending_ = false;
        phase_start_s_ = t;
        if (goal_ == Goal::kExplore) {
          // Look from here before choosing again; the frame comes with the next tick.
          frontier_blacklist_.push_back(drive_goal_.position());
          phase_ = Phase::kChoose;
          detect_pending_ = true;
          Command look = Hold();
          look.request_rgbd = true;
          return look;
        } else if (goal_ == Goal::kGrasp) {
          phase_ = Phase::kGraspLook;
        } else if (goal_ == Goal::kGraspFinal) {
          StartArmGrasp(obs, pose, t);
          return Hold();
        } else if (goal_ == Goal::kPerson) {
          GoToPerson(pose, t);  // there: hands the object over
        } else {
          if (view_ == 0 && !learning) Log(t, "arrived", current_);
          phase_ = Phase::kAim;
        }
      } else if (t - phase_start_s_ > nav_budget_s_) {
        follower_.Stop();
        DriveFailed(t, "navigation timed out");
        return Hold();
      } else if (t - progress_anchor_s_ >= p_.stuck_window_s) {
        const bool stuck =
            (pose.position() - progress_anchor_).norm() < p_.stuck_distance_m &&
            (follower_.path().back() - pose.position()).norm() > 2 * p_.follower.goal_tolerance_m;
        progress_anchor_ = pose.position();
        progress_anchor_s_ = t;
        if (stuck) {
          follower_.Stop();
          if (++recoveries_ > p_.max_recoveries) {
            DriveFailed(t, "stuck");
            return Hold();
          }
          // Back away from the nearest thing the laser sees.
          Eigen::Vector2d nearest(1, 0);
          double best = std::numeric_limits<double>::infinity();
          for (const auto& q : scan_B_) {
            if (q.norm() < best) best = q.norm(), nearest = q;
          }
          backoff_dir_B_ = -nearest.normalized();
          Log(t, "recovery", current_, "stuck; backing off");
          phase_ = Phase::kRecover;
          phase_start_s_ = t;
          return Hold();
        }
      }
      return cmd;
    }
    case Phase::kRecover: {
      if (t - phase_start_s_ >= p_.backoff_s) {
        Replan(pose, t, "after backing off");
        return Hold();
      }
      Command cmd = Hold();
      cmd.vx_mps = 0.15 * backoff_dir_B_.x();
      cmd.vy_mps = 0.15 * backoff_dir_B_.y();
      return Guard(cmd);
    }
    case Phase::kAim: {
      const MapTable& table = map_.tables[current_];
      const Eigen::Vector3d target_W(table.pose.x_m, table.pose.y_m, table.height_m);
      const Eigen::Vector3d target_B = pose.ToIsometry().inverse() * target_W;
      const auto [pan, tilt] = robots::HeadLookAt(robot_, target_B);
      head_pan_ = pan;
      head_tilt_ = tilt;
      Command cmd = Hold();
      const bool settled = std::abs(obs.joints.head_pan_rad - pan) < p_.head_tolerance_rad &&
                           std::abs(obs.joints.head_tilt_rad - tilt) < p_.head_tolerance_rad;
      if (t - phase_start_s_ >= p_.head_settle_s && settled) {
        cmd.request_rgbd = true;
        phase_ = Phase::kCapture;
      }
      return cmd;
    }
    case Phase::kGraspLook:
      return GraspLook(obs, pose, t);
    case Phase::kArm:
      return RunArm(obs, pose, t);
    case Phase::kCapture: {
      Command cmd = Hold();
      if (!obs.rgbd) {
        cmd.request_rgbd = true;
        return cmd;
      }
      Perceive(obs);
      return Hold();
    }
  }
  return Hold();
}

bool Agent::Decide(const Pose2& pose, double t) {
  if (state_ == QueryState::kLearning) return ChooseWander(pose, t);
  // Each round either ends the query, moves the robot, or changes the world model (an
  // oracle answer, a table dropped), so the rounds are bounded by twice the tables.
  for (std::size_t round = 0; round <= 2 * map_.tables.size() + 1; ++round) {
    const TaskPlan plan = PlanDelivery(world_, DeliveryGoal{query_, person_node_});
    NodeId container;
    BeliefAbout(world_, query_, &container);
    const auto table_it = std::find(table_nodes_.begin(), table_nodes_.end(), container);
    const int table =
        table_it == table_nodes_.end() ? -1 : static_cast<int>(table_it - table_nodes_.begin());
    if (plan.status != TaskPlanStatus::kPlanned) {
      Log(t, "unreachable", table, plan.reason);
      world_.RemoveEdgesFrom(EdgeKind::kBelievedAt, sought_node_);
      if (table >= 0) Drop(table);
      continue;
    }
    const TaskAction& first = plan.actions.front();
    if (first.kind == ActionKind::kAskOracle) {
      if (unvisited_.empty() && !map_.complete) {
        if (!scanned_) return false;  // nothing to explore from before the first scan
        if (Explore(pose, t)) return true;
      }
      if (unvisited_.empty()) {
        state_ = QueryState::kNotFound;
        std::string detail = map_.complete ? "all reachable tables inspected"
                                           : "all reachable tables inspected; no frontier left";
        if (!unreachable_.empty()) {
          detail += "; unreachable:";
          for (const auto& n : unreachable_) detail += " " + n;
        }
        Log(t, "gave_up", -1, detail);
        return false;
      }
      SearchContext ctx;
      ctx.map = &map_;
      ctx.query = query_;
      ctx.robot = pose;
      ctx.unvisited = unvisited_;
      ctx.path_from_robot = [&](int i) {
        return PathLength(pose.position(), ApproachPose(i).position());
      };
      if (distances_stale_) UpdateTableDistances();  // a door closed or opened since
      ctx.path_between = [&](int i, int j) { return table_distance_[i][j]; };
      AddSemantics(&ctx);
      std::string note;
      ctx.note = &note;
      const int next = policy_->Next(ctx, &rng_);
      if (!note.empty()) Log(t, "fallback", next, note);
      world_.RemoveEdgesFrom(EdgeKind::kBelievedAt, sought_node_);
      world_.SetEdge(EdgeKind::kBelievedAt, sought_node_, table_nodes_[next], 1.0, t);
      Log(t, "ask_oracle", next, policy_->name());
      if (p_.rank_only) {
        state_ = QueryState::kRanked;
        return false;
      }
      continue;
    }
    std::string text;
    for (const auto& a : plan.actions) text += (text.empty() ? "" : " ") + ToString(a, world_);
    Log(t, "plan", table, text);
    if (holding_) return GoToPerson(pose, t);
    if (p_.deliver && found_target_) return StartGrasp(pose, t);
    current_ = table;
    view_ = 0;
    visit_likely_.reset();
    if (DriveToView(pose, t)) return true;
    world_.RemoveEdgesFrom(EdgeKind::kBelievedAt, sought_node_);
    Drop(table);
  }
  state_ = QueryState::kNotFound;
  Log(t, "gave_up", -1, "the planner made no progress");
  return false;
}

void Agent::Drop(int table) {
  world_.RemoveEdge(EdgeKind::kBelievedAt, sought_node_, table_nodes_[table]);
  const auto it = std::find(unvisited_.begin(), unvisited_.end(), table);
  if (it != unvisited_.end()) unvisited_.erase(it);
  const Node& n = world_.node(table_nodes_[table]);
  if (!n.searched && std::find(unreachable_.begin(), unreachable_.end(), map_.tables[table].name) ==
                         unreachable_.end()) {
    unreachable_.push_back(map_.tables[table].name);
  }
}

void Agent::SeeObstacles(const Observation& obs, const Pose2& pose) {
  const LaserScan& scan = obs.base_scan;
  if (scan.ranges_m.empty()) return;
  scan_B_.clear();
  std::vector<Eigen::Vector2d> ends_W;
  std::vector<std::uint8_t> hit;
  const Eigen::Isometry3d X_WL = pose.ToIsometry() * X_BL_;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r < 0.05) continue;
    const double a = scan.angle_min_rad + i * scan.angle_increment_rad;
    const bool is_hit = r < scan.range_max_m;
    const double range = std::min(r, scan.range_max_m);
    const Eigen::Vector3d p_L(range * std::cos(a), range * std::sin(a), 0);
    if (is_hit) scan_B_.push_back((X_BL_ * p_L).head<2>());
    ends_W.push_back((X_WL * p_L).head<2>());
    hit.push_back(is_hit);
  }
  if (!p_.laser_obstacles) return;
  scanned_ = true;
  if (!grid_.IntegrateScan(X_WL.translation().head<2>(), ends_W, hit)) return;
  UpdateDoors(obs.stamp_s);
  CheckPath(pose, obs.stamp_s);
}

void Agent::CheckPath(const Pose2& pose, double t) {
  if (phase_ != Phase::kNavigate || !follower_.active()) return;
  const auto blocked = PathBlockedAt();
  if (!blocked) return;
  follower_.Stop();
  if (goal_ == Goal::kExplore) {
    phase_ = Phase::kChoose;  // the nearest frontier may be another one now
    return;
  }
  std::ostringstream detail;
  detail.precision(3);
  detail << "path blocked at (" << blocked->x() << ", " << blocked->y() << ")";
  if (++replans_ > p_.max_replans) {
    DriveFailed(t, detail.str() + "; too many replans");
    return;
  }
  Replan(pose, t, detail.str());
}

bool Agent::Replan(const Pose2& pose, double t, const std::string& why) {
  const double remaining = std::max(0.0, nav_budget_s_ - (t - phase_start_s_));
  const int recoveries = recoveries_, replans = replans_;
  if (!DriveTo(drive_goal_, goal_, pose, t, why)) {
    DriveFailed(t, "");
    return false;
  }
  recoveries_ = recoveries, replans_ = replans;
  nav_budget_s_ += remaining;  // the new path's drive time, and what was left of the old
  return true;
}

std::optional<Eigen::Vector2d> Agent::PathBlockedAt() const {
  const auto& path = follower_.path();
  const double step = 0.5 * grid_.resolution();
  for (std::size_t i = follower_.segment(); i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a = path[i], b = path[i + 1];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      const Eigen::Vector2i c = grid_.ToCell(p);
      // Only what the laser saw blocks a path planned on the prior map.
      if (!grid_.Free(c) && (pose_estimate().position() - p).norm() > 0.05) {
        bool seen = false;
        const int r = static_cast<int>(std::ceil(0.35 / grid_.resolution()));
        for (int dy = -r; dy <= r && !seen; ++dy)
          for (int dx = -r; dx <= r && !seen; ++dx)
            seen = grid_.SeenObstacle(c + Eigen::Vector2i(dx, dy));
        if (seen) return p;
      }
    }
  }
  return std::nullopt;
}

void Agent::UpdateDoors(double t) {
  for (std::size_t i = 0; i < map_.doors.size(); ++i) {
    const MapDoor& d = map_.doors[i];
    bool passable = false;
    for (double u = -0.5 * d.width_m; u <= 0.5 * d.width_m && !passable;
         u += 0.5 * grid_.resolution()) {
      const Eigen::Vector2i c = grid_.ToCell(d.center + u * d.axis);
      passable = grid_.Free(c) || !grid_.Known(c);  // not seen yet: believed open
    }
    Node& n = world_.mutable_node(door_nodes_[i]);
    if (n.blocked == !passable) continue;
    n.blocked = !passable;
    n.stamp_s = t;
    distances_stale_ = true;
    Log(t, passable ? "door_open" : "door_blocked", -1, d.name);
  }
}

Command Agent::Guard(Command cmd) const {
  Eigen::Vector2d v(cmd.vx_mps, cmd.vy_mps);
  const auto stop_toward = [&](const Eigen::Vector2d& q_B, double distance) {
    const double d = q_B.norm();
    if (d - robot_.base_radius_m > distance || d < 1e-6) return;
    const Eigen::Vector2d u = q_B / d;
    const double toward = v.dot(u);
    if (toward > 0) v -= toward * u;
  };
  for (const auto& q : scan_B_) stop_toward(q, p_.safety_distance_m);
  const Eigen::Isometry2d X_BW = Eigen::Isometry2d(Eigen::Translation2d(estimate_.position()) *
                                                   Eigen::Rotation2Dd(estimate_.yaw_rad))
                                     .inverse();
  for (const auto& [a, b] : guard_segments_) {
    const Eigen::Vector2d p = estimate_.position();
    stop_toward(X_BW * ClosestPointOnSegment(p, a, b), p_.map_guard_distance_m);
  }
  const double reach = robot_.base_radius_m + p_.seen_guard_distance_m + grid_.resolution();
  const Eigen::Vector2i lo = grid_.ToCell(estimate_.position() - Eigen::Vector2d(reach, reach));
  const Eigen::Vector2i hi = grid_.ToCell(estimate_.position() + Eigen::Vector2d(reach, reach));
  for (int y = lo.y(); y <= hi.y(); ++y) {
    for (int x = lo.x(); x <= hi.x(); ++x) {
      if (grid_.SeenObstacle({x, y})) {
        stop_toward(X_BW * grid_.ToWorld({x, y}),
                    p_.seen_guard_distance_m + 0.5 * grid_.resolution());
      }
    }
  }
  cmd.vx_mps = v.x();
  cmd.vy_mps = v.y();
  return cmd;
}

perception::TableRegion Agent::RegionOf(int table) const {
  const MapTable& m = map_.tables[table];
  return perception::TableRegion::Of(m.pose, m.length_m, m.width_m, m.height_m);
}

std::vector<int> Agent::GlimpseTables(const Observation& obs, const Pose2& pose, double t) const {
  std::vector<int> out;
  if (!intrinsics_) return out;  // no frame seen yet: the camera's resolution is unknown
  const Eigen::Isometry3d X_WC =
      pose.ToIsometry() *
      robots::HeadCameraInBase(robot_, obs.joints.head_pan_rad, obs.joints.head_tilt_rad);
  const bool learning = state_ == QueryState::kLearning;
  for (int k : unvisited_) {
    if ((k == current_ && !learning) || t - last_glimpse_s_[k] < p_.glimpse_period_s) continue;
    if (perception::AttendTable(RegionOf(k), *intrinsics_, X_WC, p_.inspect.attention).in_view)
      out.push_back(k);
  }
  return out;
}

bool Agent::Glimpse(const Observation& obs, const Pose2& pose, double t) {
  intrinsics_ = obs.rgbd->intrinsics;
  const Eigen::Isometry3d X_WC = pose.ToIsometry() * obs.rgbd->X_BC;
  std::optional<std::pair<double, int>> seen;  // (confidence, table) of the query
  const bool learning = state_ == QueryState::kLearning;
  for (int k : unvisited_) {
    if ((k == current_ && !learning) || t - last_glimpse_s_[k] < p_.glimpse_period_s) continue;
    const perception::TableRegion region = RegionOf(k);
    if (!perception::AttendTable(region, *intrinsics_, X_WC, p_.inspect.attention).in_view)
      continue;
    last_glimpse_s_[k] = t;
    const perception::Inspection v =
        perception::InspectTable(*obs.rgbd, X_WC, region, recognizer_, p_.inspect);
    Learn(k, v, t);
    std::ostringstream labels;
    labels << v.segmentation.objects.size() << " objects:";
    for (std::size_t i = 0; i < v.recognitions.size(); ++i) {
      const perception::Recognition& r = v.recognitions[i];
      labels << " " << r.label << "(" << std::lround(100 * r.confidence) << "%)";
      if (!learning && r.label == query_ && r.confidence >= p_.min_confidence &&
          (!seen || r.confidence > seen->first))
        seen = std::make_pair(r.confidence, k);
    }
    Log(t, "glimpse", k, labels.str());
  }
  if (!seen) return false;
  // Divert: the table where the query was seen becomes the one to inspect next.
  Log(t, "divert", seen->second,
      "saw " + query_ + " (" + std::to_string(std::lround(100 * seen->first)) + "%) while " +
          (goal_ == Goal::kExplore ? "exploring"
                                   : "driving to table " + map_.tables[current_].name));
  follower_.Stop();
  world_.RemoveEdgesFrom(EdgeKind::kBelievedAt, sought_node_);
  world_.SetEdge(EdgeKind::kBelievedAt, sought_node_, table_nodes_[seen->second], seen->first, t);
  current_ = seen->second;
  view_ = 0;
  visit_likely_.reset();
  if (!DriveToView(pose, t)) {
    Drop(current_);
    phase_ = Phase::kChoose;
  }
  return true;
}

void Agent::Perceive(const Observation& obs) {
  intrinsics_ = obs.rgbd->intrinsics;
  const double t = obs.stamp_s;
  const Eigen::Isometry3d X_WC = estimate_.ToIsometry() * obs.rgbd->X_BC;
  // A table found while exploring may have been seen in part: this close view shows it whole.
  if (!map_.complete) DetectNewTables(obs, estimate_, t);
  const perception::Inspection seen =
      perception::InspectTable(*obs.rgbd, X_WC, RegionOf(current_), recognizer_, p_.inspect);
  Learn(current_, seen, t);
  const perception::TabletopResult& seg = seen.segmentation;
  std::ostringstream labels;
  labels << (seg.plane_found ? "" : "no table plane; ") << seg.objects.size() << " objects:";
  // The query is found where it is the best label with min_confidence. Where it is only
  // likely (best label with less, or among the top-k with min_likely_confidence), the robot
  // looks again from the table's other side; from the last view it accepts a best label.
  std::optional<std::pair<double, GraspTarget>> hit, likely;
  bool unrecognized = false;
  for (std::size_t i = 0; i < seg.objects.size(); ++i) {
    const auto& o = seg.objects[i];
    const perception::Recognition& r = seen.recognitions[i];
    labels << " " << r.label << "(" << std::lround(100 * r.confidence) << "%"
           << (o.merged ? ", merged" : "") << ")";
    unrecognized = unrecognized || o.merged || r.label == perception::kUnknownLabel;
    if (r.label != perception::kUnknownLabel && r.confidence >= p_.min_likely_confidence) {
      world_.Observe(r.label, o.centroid_W, r.confidence, table_nodes_[current_], t);
    }
    const GraspTarget target = GraspTarget::Of(o, seg.plane_height_m);
    if (r.label == query_ && r.confidence >= p_.min_confidence &&
        (!hit || r.confidence > hit->first)) {
      hit = std::make_pair(r.confidence, target);
    }
    for (std::size_t k = 0; k < r.top_k.size(); ++k) {
      const auto& [label, posterior] = r.top_k[k];
      if (label != query_ || posterior < p_.min_likely_confidence) continue;
      // A best label counts at the last view; a runner-up only earns another look.
      const double score = k == 0 ? posterior : -posterior;
      if (!likely || score > likely->first) likely = std::make_pair(score, target);
    }
  }
  Log(t, "inspected", current_, labels.str());
  if (state_ == QueryState::kLearning) {
    phase_ = Phase::kChoose;  // wandering: on to the next table
    return;
  }
  if (likely && (!visit_likely_ || likely->first > visit_likely_->first)) visit_likely_ = likely;
  const bool another_view = p_.second_view && view_ + 1 < views_[current_].size();
  if (!hit && !another_view && visit_likely_ && visit_likely_->first > 0) hit = visit_likely_;
  if (hit) {
    Log(t, "found", current_, query_, hit->second.centroid_W);
    if (!p_.deliver) {
      state_ = QueryState::kFound;
      return;
    }
    found_target_ = hit->second;
    found_node_ = world_.Observe(query_, hit->second.centroid_W, std::abs(hit->first),
                                 table_nodes_[current_], t);
    phase_ = Phase::kChoose;
    return;
  }
  if (another_view && (unrecognized || likely)) {
    ++view_;
    Log(t, "verify", current_,
        likely ? query_ + " is likely here: looking again" : "an object was not recognized");
    if (DriveToView(estimate_, t)) return;
  }
  Log(t, "miss", current_);
  world_.mutable_node(table_nodes_[current_]).searched = true;
  // Sightings of the query here were not good enough to accept: the planner must not come back.
  for (NodeId o : world_.Nodes(NodeKind::kObject)) {
    if (world_.node(o).label == query_) world_.RemoveEdge(EdgeKind::kOn, o, table_nodes_[current_]);
  }
  world_.RemoveEdgesFrom(EdgeKind::kBelievedAt, sought_node_);
  Drop(current_);
  phase_ = Phase::kChoose;
}

}  // namespace seekbench::planning
