#include "planning/behaviour.h"

#include "core/geometry2d.h"
#include "perception/attention.h"

namespace seekbench::planning {

const char* BehaviourStatusName(BehaviourStatus s) {
  switch (s) {
    case BehaviourStatus::kRunning:
      return "running";
    case BehaviourStatus::kSucceeded:
      return "succeeded";
    case BehaviourStatus::kFailed:
      return "failed";
  }
  return "?";
}

perception::Inspection AgentContext::See(const RgbdFrame& frame, const Eigen::Isometry3d& X_WC,
                                         const perception::TableRegion& table,
                                         const perception::InspectParams& p) const {
  if (!privileges.Has(Privilege::kPerception)) {
    return perception::InspectTable(frame, X_WC, table, recognizer, p);
  }
  // Ground truth: the objects the simulator says the frame shows, each labelled for certain.
  perception::Inspection out;
  out.attention = perception::AttendTable(table, frame.intrinsics, X_WC, p.attention);
  if (p.use_attention && out.attention.roi.empty()) return out;  // the table is out of the image
  out.segmentation.plane_found = true;
  out.segmentation.plane_height_m = table.height_m;
  for (const TrueObject& o : privileged->ObjectsInView(frame, table)) {
    perception::ObjectCandidate c;
    c.centroid_W = o.centroid_W;
    c.extent_m = o.extent_m;
    c.yaw_rad = o.yaw_rad;
    c.num_points = 1;
    out.segmentation.objects.push_back(c);
    perception::Recognition r;
    r.label = r.geometry_label = r.appearance_label = o.label;
    r.confidence = 1.0;
    r.top_k = {{o.label, 1.0}};
    out.recognitions.push_back(r);
  }
  return out;
}

void AgentContext::SetArm(Command* cmd) const {
  if (k.Holding()) {
    cmd->arm_rad.assign(k.carry_arm_rad.begin(), k.carry_arm_rad.end());
    cmd->gripper_m = 0.0;
  } else {
    cmd->arm_rad = robots::ArmFoldVector(robot);
  }
}

Command AgentContext::Hold() const {
  Command cmd;
  cmd.head_pan_rad = k.head_pan_rad;
  cmd.head_tilt_rad = k.head_tilt_rad;
  SetArm(&cmd);
  return cmd;
}

Command AgentContext::Guard(Command cmd) const {
  Eigen::Vector2d v(cmd.vx_mps, cmd.vy_mps);
  const auto stop_toward = [&](const Eigen::Vector2d& q_B, double distance) {
    const double d = q_B.norm();
    if (d - robot.base_radius_m > distance || d < 1e-6) return;
    const Eigen::Vector2d u = q_B / d;
    const double toward = v.dot(u);
    if (toward > 0) v -= toward * u;
  };
  for (const auto& q : k.scan_B) stop_toward(q, params.safety_distance_m);
  const Pose2& pose = k.estimate;
  const Eigen::Isometry2d X_BW =
      Eigen::Isometry2d(Eigen::Translation2d(pose.position()) * Eigen::Rotation2Dd(pose.yaw_rad))
          .inverse();
  for (const auto& [a, b] : k.guard_segments) {
    stop_toward(X_BW * ClosestPointOnSegment(pose.position(), a, b), params.map_guard_distance_m);
  }
  const OccupancyGrid& grid = k.grid;
  const double reach = robot.base_radius_m + params.seen_guard_distance_m + grid.resolution();
  const Eigen::Vector2i lo = grid.ToCell(pose.position() - Eigen::Vector2d(reach, reach));
  const Eigen::Vector2i hi = grid.ToCell(pose.position() + Eigen::Vector2d(reach, reach));
  for (int y = lo.y(); y <= hi.y(); ++y) {
    for (int x = lo.x(); x <= hi.x(); ++x) {
      if (grid.SeenObstacle({x, y})) {
        stop_toward(X_BW * grid.ToWorld({x, y}),
                    params.seen_guard_distance_m + 0.5 * grid.resolution());
      }
    }
  }
  cmd.vx_mps = v.x();
  cmd.vy_mps = v.y();
  return cmd;
}

}  // namespace seekbench::planning
