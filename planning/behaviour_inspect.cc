// Inspect: aim, capture, recognize, verify; another view while undecided, within the budget.
#include <cmath>
#include <sstream>

#include "perception/inspect.h"
#include "planning/behaviours.h"
#include "planning/table_views.h"
#include "planning/updaters.h"

namespace seekbench::planning {
namespace {

/// Keeps the objects whose centroid lies in the stretch of table t that frame `frame` of a
/// sweep holds (SweepFrameOf).
void KeepStretch(const MapTable& t, const std::vector<Eigen::Vector3d>& sweep, std::size_t frame,
                 perception::Inspection* seen) {
  auto& objects = seen->segmentation.objects;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (SweepFrameOf(t, sweep, objects[i].centroid_W) != frame) continue;
    if (kept != i) {
      objects[kept] = std::move(objects[i]);
      seen->recognitions[kept] = std::move(seen->recognitions[i]);
    }
    ++kept;
  }
  objects.resize(kept);
  seen->recognitions.resize(kept);
}

}  // namespace

BehaviourResult Inspect::Start(AgentContext&, double t) {
  view_ = 0;
  views_taken_ = 0;
  capturing_ = false;
  sweep_.clear();
  sweep_frame_ = 0;
  aim_W_.reset();
  aim_start_s_ = start_s_ = t;
  drive_.reset();
  return BehaviourResult::Running();
}

void Inspect::Abandon(AgentContext& ctx) {
  if (drive_) drive_->Abandon(ctx);
}

BehaviourResult Inspect::Tick(AgentContext& ctx, const Observation& obs, double dt, Command* cmd) {
  Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  const double t = obs.stamp_s;
  if (drive_) {
    const BehaviourResult r = drive_->Tick(ctx, obs, dt, cmd);
    if (r.status == BehaviourStatus::kFailed) {
      // The table was reached and seen: a view it cannot reach ends the visit on what it saw.
      drive_.reset();
      *cmd = ctx.Hold();
      return Leave(ctx, t,
                   "undecided, another view out of reach (" + r.reason +
                       "): " + Belief(ctx, k.sightings.at(table_)));
    }
    if (r.status == BehaviourStatus::kSucceeded) {
      drive_.reset();
      capturing_ = false;
      aim_start_s_ = t;
    }
    return BehaviourResult::Running();
  }
  if (t - aim_start_s_ > p.look_timeout_s) {
    *cmd = ctx.Hold();
    std::ostringstream why;
    why << "no frame of the table within " << p.look_timeout_s << " s";
    ctx.Log(t, EventType::kMiss, table_, why.str());
    return BehaviourResult::Failed(why.str(), true);
  }
  if (capturing_) {
    *cmd = ctx.Hold();
    if (!obs.rgbd) {
      cmd->request_rgbd = true;
      return BehaviourResult::Running();
    }
    return Perceive(ctx, obs);
  }
  // Aim the head at the table (across it when one frame does not hold it), or at the cluster of
  // a closer look; the frame once it has settled.
  const MapTable& table = k.map.tables[table_];
  if (!aim_W_ && sweep_.empty()) {
    sweep_ = TableSweep(
        table, k.estimate.ToIsometry(), ctx.robot,
        k.intrinsics.value_or(CameraIntrinsics::FromFovy(640, 480, ctx.robot.camera_fovy_rad)),
        ctx.learning ? 1 : p.sweep_frames, p.sweep_margin_px);
    sweep_frame_ = 0;
  }
  const Eigen::Vector3d target_W = aim_W_.value_or(sweep_[sweep_frame_]);
  const Eigen::Vector3d target_B = k.estimate.ToIsometry().inverse() * target_W;
  const auto [pan, tilt] = robots::HeadLookAt(ctx.robot, target_B);
  k.head_pan_rad = pan;
  k.head_tilt_rad = tilt;
  *cmd = ctx.Hold();
  const bool settled = std::abs(obs.joints.head_pan_rad - pan) < p.head_tolerance_rad &&
                       std::abs(obs.joints.head_tilt_rad - tilt) < p.head_tolerance_rad;
  if (t - aim_start_s_ >= p.head_settle_s && settled) {
    cmd->request_rgbd = true;
    capturing_ = true;
  }
  return BehaviourResult::Running();
}

BehaviourResult Inspect::Perceive(AgentContext& ctx, const Observation& obs) {
  Knowledge& k = ctx.k;
  const AgentParams& p = ctx.params;
  const std::string& query = k.request.label;
  k.intrinsics = obs.rgbd->intrinsics;
  const double t = obs.stamp_s;
  const Eigen::Isometry3d X_WC = k.estimate.ToIsometry() * obs.rgbd->X_BC;
  // A table found while exploring may have been seen in part: this close view shows it whole.
  if (!k.map.complete) FindTables(ctx, obs, k.estimate, t);
  perception::Inspection seen = ctx.See(*obs.rgbd, X_WC, k.RegionOf(table_), p.inspect);
  // Across a long table each frame speaks for its stretch of it only: what stands beyond is
  // another frame's, whole there (here it may be cut at the image's edge, and seen twice from
  // one place it would count twice).
  if (sweep_.size() > 1 && !aim_W_) {
    KeepStretch(k.map.tables[table_], sweep_, sweep_frame_, &seen);
  }
  Learn(ctx, table_, seen, t);
  const perception::TabletopResult& seg = seen.segmentation;
  std::ostringstream labels;
  labels << (seg.plane_found ? "" : "no table plane; ") << seg.objects.size() << " objects:";
  bool merged = false;
  const NodeId container = k.table_nodes[table_];
  for (std::size_t i = 0; i < seg.objects.size(); ++i) {
    const auto& o = seg.objects[i];
    const perception::Recognition& r = seen.recognitions[i];
    labels << " " << r.label << "(" << std::lround(100 * r.confidence) << "%"
           << (o.merged ? ", merged" : "") << ")";
    merged = merged || o.merged;
    if (r.label != perception::kUnknownLabel && r.confidence >= p.min_likely_confidence) {
      k.graph.Observe(r.label, o.centroid_W, r.confidence, container, t);
    }
  }
  ctx.Log(t, EventType::kInspected, table_, labels.str());
  capturing_ = false;
  if (ctx.learning) return BehaviourResult::Succeeded("inspected");
  ++views_taken_;

  // The one question: is the request on this table, and which cluster is it (verification.h),
  // over every view of the table since the request (glimpses included).
  TableSightings& s = See(ctx, table_, seen, X_WC.translation());
  const int target = TargetLabel(ctx);
  const perception::VerificationThresholds& thresholds = ctx.recognizer.calibration().verification;
  perception::Verdict verdict =
      target < 0 ? perception::Verdict::kAbsent : s.evidence.Decide(target, thresholds);
  std::string belief = Belief(ctx, s);
  // Back by elimination (every table searched): its best track is accepted by its share.
  if (verdict != perception::Verdict::kFound && s.revisit) {
    const double share = EliminationShare(ctx, table_);
    if (share >= thresholds.eliminate) {
      verdict = perception::Verdict::kFound;
      belief += ", by elimination " + std::to_string(std::lround(100 * share)) + "%";
    }
  }
  if (verdict == perception::Verdict::kFound) {
    const int best = s.evidence.BestTrack(target);
    const GraspTarget& hit = s.objects[best];
    ctx.Log(t, EventType::kFound, table_, query + ": " + belief, hit.centroid_W);
    k.found = hit;
    k.found_node = k.graph.Observe(query, hit.centroid_W,
                                   s.evidence.TargetProbability(best, target), container, t);
    k.graph.mutable_node(k.found_node).verified = true;
    return BehaviourResult::Succeeded("found");
  }
  // A long table seen in part: the next stretch of it, from where the robot stands.
  if (sweep_frame_ + 1 < sweep_.size() && !aim_W_) {
    ++sweep_frame_;
    aim_start_s_ = t;
    ctx.Log(t, EventType::kVerify, table_,
            belief + ": panning across the table, frame " + std::to_string(sweep_frame_ + 1) +
                " of " + std::to_string(sweep_.size()));
    return BehaviourResult::Running();
  }
  // Undecided, or absent but for a merged cluster that may hide it: another view, within the
  // scenario's budget: the table's other free side, then closer at the best cluster.
  const bool unsure = verdict == perception::Verdict::kUndecided ||
                      (verdict == perception::Verdict::kAbsent && merged);
  // Places looked from so far: the approach, the other sides taken, a closer look (a sweep's
  // frames share one).
  const int places = static_cast<int>(view_) + 1 + (aim_W_ ? 1 : 0);
  const bool look_again =
      unsure && p.second_view && places < p.verify_views && t - start_s_ < p.verify_s;
  std::optional<Navigate::Goal> next;
  std::string why;
  if (look_again && view_ + 1 < k.views[table_].size()) {
    ++view_;
    next = Navigate::Goal{k.views[table_][view_], Navigate::Purpose::kSecondView, table_};
    why = "looking from another side";
  } else if (look_again && !aim_W_) {
    const int best = target < 0 ? -1 : s.evidence.BestTrack(target);
    const double p_best = best < 0 ? 0.0 : s.evidence.TargetProbability(best, target);
    if (p_best >= p.min_likely_confidence) {
      const Eigen::Vector3d& at = s.objects[best].centroid_W;
      if (const auto pose = CloserView(k.grid, k.map.tables[table_], at.head<2>(),
                                       p.closer_distance_m, p.closer_bearing_rad)) {
        aim_W_ = at;
        next = Navigate::Goal{*pose, Navigate::Purpose::kSecondView, table_};
        why = "looking closer at the best cluster";
      }
    }
  }
  if (next) {
    ctx.Log(
        t, EventType::kVerify, table_,
        belief +
            (verdict == perception::Verdict::kUndecided ? ": undecided" : ": a cluster is merged") +
            ", " + why);
    sweep_.clear();
    sweep_frame_ = 0;
    drive_ = std::make_unique<Navigate>(*next);
    if (drive_->Start(ctx, t).running()) return BehaviourResult::Running();
    drive_.reset();
  }
  return Leave(ctx, t,
               std::string(target < 0 ? "a label the recognizer does not know"
                                      : perception::VerdictName(verdict)) +
                   ": " + belief);
}

BehaviourResult Inspect::Leave(AgentContext& ctx, double t, const std::string& why) {
  Knowledge& k = ctx.k;
  const std::string& query = k.request.label;
  const NodeId container = k.table_nodes[table_];
  ctx.Log(t, EventType::kMiss, table_, why);
  k.graph.mutable_node(container).searched = true;
  k.sightings.at(table_).visited = true;
  // Sightings of the request here were not good enough to accept: the planner must not come
  // back.
  for (NodeId o : k.graph.Nodes(NodeKind::kObject)) {
    if (k.graph.node(o).label == query) k.graph.RemoveEdge(EdgeKind::kOn, o, container);
  }
  k.graph.RemoveEdgesFrom(EdgeKind::kBelievedAt, k.sought);
  k.Drop(table_);
  return BehaviourResult::Succeeded("miss");
}

}  // namespace seekbench::planning
