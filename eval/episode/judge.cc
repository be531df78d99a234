#include "eval/episode/judge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/geometry2d.h"
#include "core/json.h"
#include "eval/episode/scene_to_map.h"
#include "planning/path_planner.h"
#include "robots/shelly.h"

namespace seekbench::eval {
namespace {

double DistanceToTable(const scenes::Table& t, const Eigen::Vector2d& p) {
  return DistanceToRect(t.pose, t.length_m, t.width_m, p);
}

// The true base pose at (or just after) time t.
const TrajectorySample* At(const EpisodeTrace& trace, double t) {
  auto it =
      std::lower_bound(trace.trajectory.begin(), trace.trajectory.end(), t,
                       [](const TrajectorySample& s, double v) { return s.stamp_s < v - 1e-9; });
  if (it == trace.trajectory.end())
    return trace.trajectory.empty() ? nullptr : &trace.trajectory.back();
  return &*it;
}

// The true floor plan as a grid: the prior map's walls, tables and furniture and the hazards
// the prior map does not show.
planning::OccupancyGrid TrueGrid(const scenes::SceneSpec& spec) {
  planning::PriorMap map = PriorMapFromScene(spec);
  planning::GridParams g;
  // A door leaf is thinner than a cell: rasterize it a cell thick so no path slips through.
  for (const auto& h : spec.hazards) {
    map.obstacles.push_back({h.pose, h.length_m, std::max(h.width_m, 2 * g.resolution_m)});
  }
  g.robot_radius_m = robots::ShellyParams{}.base_radius_m;
  return planning::OccupancyGrid(map, g);
}

// Distance from p to a box (0 inside it).
double DistanceToBox(const TrueBox& b, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_B = b.orientation_W.conjugate() * (p_W - b.center_W);
  return (p_B.cwiseAbs() - 0.5 * b.size_m).cwiseMax(0.0).norm();
}

}  // namespace

int NearestObject(const std::vector<TrueBox>& objects_W, const Eigen::Vector3d& p_W,
                  double* distance_m) {
  int best = -1;
  double best_box = 0.0, best_centre = 0.0;
  for (int i = 0; i < static_cast<int>(objects_W.size()); ++i) {
    const double box = DistanceToBox(objects_W[i], p_W);
    const double centre = (objects_W[i].center_W - p_W).norm();
    if (best < 0 || box < best_box - 1e-12 ||
        (std::abs(box - best_box) <= 1e-12 && centre < best_centre)) {
      best = i, best_box = box, best_centre = centre;
    }
  }
  if (distance_m) *distance_m = best_box;
  return best;
}

std::vector<ResultRow> Score(const EpisodeTrace& trace, const JudgeParams& params) {
  std::vector<ResultRow> rows;
  char hash[17];
  std::snprintf(hash, sizeof(hash), "%016llx",
                static_cast<unsigned long long>(trace.trajectory_hash));
  std::string privileges;
  for (const auto& p : trace.privileges) privileges += (privileges.empty() ? "" : ",") + p;
  const planning::OccupancyGrid truth = TrueGrid(trace.spec);
  for (const QueryRecord& q : trace.queries) {
    ResultRow r;
    r.collisions = q.collisions;
    r.query_index = q.index;
    r.query = q.category;
    r.request = q.request;
    r.target_table = q.target_table;
    r.fallback = q.fallback;
    if (!q.semantic_scores.empty()) {
      // Six decimals are all the temperature fit and the report use.
      Json scores = Json::array();
      for (const auto& v : q.semantic_scores) {
        scores.push_back(v ? Json(std::round(*v * 1e6) / 1e6) : Json(nullptr));
      }
      r.semantic_scores = DumpJson(scores);
    }
    r.privileges = privileges;
    r.uncarried_objects = q.uncarried_objects;
    r.uncarried_s = q.uncarried_s;
    r.picked_s = q.stages.picked_s;
    r.carried_s = q.stages.carried_s;
    r.delivered_s = q.stages.delivered_s;
    r.grasp_attempts = q.stages.grasp_attempts;
    r.drops = q.stages.drops;
    r.arm_collisions = q.stages.arm_collisions;
    r.trajectory_hash = hash;
    r.sim_time_s = q.end_s - q.start_s;
    r.wall_time_s = trace.wall_time_s;
    // Path length: true base motion while this query was searched.
    const TrajectorySample* prev = nullptr;
    double error_sum = 0.0, error_max = 0.0;
    int samples = 0;
    for (const auto& s : trace.trajectory) {
      if (s.query != q.index) continue;
      if (prev) r.path_length_m += (s.truth.position() - prev->truth.position()).norm();
      prev = &s;
      const double e = s.localization_error_m;
      error_sum += e;
      error_max = std::max(error_max, e);
      ++samples;
    }
    if (samples > 0) {
      r.localization_error_m = error_sum / samples;
      r.localization_error_max_m = error_max;
    }
    std::optional<double> shortest;
    if (q.target_table >= 0 && q.target_table < static_cast<int>(trace.approach_poses.size())) {
      const planning::PlanResult p = planning::PlanPath(
          truth, q.start_pose.position(), trace.approach_poses[q.target_table].position(), {});
      if (p.status == planning::PlanStatus::kOk) shortest = p.length_m;
    }
    bool target_unreachable = !shortest;
    // Arrivals, validated against the true pose, and inspection time before the right one.
    double inspection_s = 0.0, arrived_at = -1.0;
    bool first = true;
    std::optional<Eigen::Vector3d> reported;
    for (std::size_t e = q.first_event; e < q.end_event; ++e) {
      const auto& ev = trace.events[e];
      if (ev.type == planning::EventType::kArrived &&
          ev.table >= 0) {  // -1: a plane the agent took for a table
        const TrajectorySample* s = At(trace, ev.stamp_s);
        const bool really_there =
            s && DistanceToTable(trace.spec.tables[ev.table], s->truth.position()) <=
                     params.arrival_tolerance_m;
        if (!really_there) continue;
        ++r.containers_visited;
        if (first) r.first_correct = ev.table == q.target_table;
        first = false;
        if (ev.table == q.target_table && !r.time_to_container_s) {
          r.time_to_container_s =
              ev.stamp_s - q.start_s - (params.exclude_inspection_time ? inspection_s : 0.0);
        }
        arrived_at = ev.stamp_s;
      } else if ((ev.type == planning::EventType::kMiss ||
                  ev.type == planning::EventType::kFound) &&
                 arrived_at >= 0) {
        // The visit lasts from arrival to its decision (views from both sides included).
        inspection_s += ev.stamp_s - arrived_at;
        arrived_at = -1.0;
      }
      if (ev.type == planning::EventType::kInspected) ++r.views_taken;
      if ((ev.type == planning::EventType::kMiss || ev.type == planning::EventType::kFound) &&
          ev.table >= 0 && ev.table == q.target_table)
        r.decision = planning::VerdictOf(ev);
      if (ev.type == planning::EventType::kFound) {
        reported = ev.position_W;
        double distance_m = 0.0;
        if (!r.found_s &&
            NearestObject(q.objects_start_W, ev.position_W, &distance_m) == q.target_index &&
            distance_m <= params.found_tolerance_m) {
          r.found_s = ev.stamp_s - q.start_s;
        }
      }
      if (ev.type == planning::EventType::kReplan || ev.type == planning::EventType::kRecovery)
        ++r.replans;
      if (ev.type == planning::EventType::kUnreachable && ev.table == q.target_table)
        target_unreachable = true;
    }
    r.verification_s = inspection_s;
    if (q.outcome == "ranked") {
      // Rank only: the first table the policy named is the one scored.
      for (std::size_t e = q.first_event; e < q.end_event; ++e) {
        if (trace.events[e].type != planning::EventType::kAskOracle) continue;
        r.first_correct = trace.events[e].table == q.target_table;
        break;
      }
    }
    if (q.outcome == "ranked") {
      r.status = r.first_correct ? RowStatus::kSuccess : RowStatus::kFailure;
      if (!r.first_correct) r.failure_reason = "wrong_first_choice";
    } else if (q.outcome == "delivered") {
      r.status =
          RowStatus::kSuccess;  // the harness saw the target between the fingers at the hand-over
    } else if (q.outcome == "found" && reported) {
      // Found: the true object nearest the reported position is the target, and near enough.
      double distance_m = 0.0;
      const int nearest = NearestObject(q.objects_W, *reported, &distance_m);
      if (nearest >= 0) {
        r.reported_object = trace.spec.objects[nearest].name;
        r.reported_distance_m = distance_m;
      }
      r.target_offset_m = (*reported - q.target_position_W).head<2>().norm();
      if (nearest != q.target_index) {
        r.status = RowStatus::kFailure;
        r.failure_reason = "wrong_object";
      } else if (distance_m > params.found_tolerance_m) {
        r.status = RowStatus::kFailure;
        r.failure_reason = "off_target";
      } else {
        r.status = RowStatus::kSuccess;
      }
    } else {
      r.status = RowStatus::kFailure;
      r.failure_reason = (q.outcome == "sim_diverged" || q.outcome == "unstable_scene") &&
                                 !trace.failure_reason.empty()
                             ? trace.failure_reason
                         : q.outcome == "not_found" && target_unreachable ? "target_unreachable"
                                                                          : q.outcome;
    }
    if (shortest && q.outcome != "ranked") {  // a rank-only query goes nowhere
      r.spl =
          r.status == RowStatus::kSuccess ? *shortest / std::max(r.path_length_m, *shortest) : 0.0;
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace seekbench::eval
