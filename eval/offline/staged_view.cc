#include "eval/offline/staged_view.h"

#include <cmath>
#include <stdexcept>

namespace seekbench::eval {

perception::TableRegion RegionOf(const scenes::Table& t) {
  return perception::TableRegion::Of(t.pose, t.length_m, t.width_m, t.height_m);
}

Pose2 ViewPoseAround(const scenes::Table& t, const Eigen::Vector2d& object_xy, double min_m,
                     double max_m, const robots::ShellyParams& robot, Rng* rng) {
  Pose2 base;
  for (int tries = 0; tries < 50; ++tries) {
    const double bearing = rng->Uniform(-M_PI, M_PI);
    const double dist = rng->Uniform(min_m, max_m);
    const Eigen::Vector2d p =
        object_xy + dist * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    const Eigen::Vector2d rel = p - t.pose.position();
    const double clear = robot.base_radius_m + 0.05;
    if (std::abs(rel.x()) < 0.5 * t.length_m + clear && std::abs(rel.y()) < 0.5 * t.width_m + clear)
      continue;
    const Eigen::Vector2d to = object_xy - p;
    base = Pose2{p.x(), p.y(), std::atan2(to.y(), to.x())};
    break;
  }
  return base;
}

const perception::ObjectCandidate* StagedObjectCluster(const perception::TabletopResult& seg,
                                                       const scenes::ObjectInstance& o) {
  const Eigen::Vector3d centre = o.position_W + Eigen::Vector3d(0, 0, 0.5 * o.size_m.z());
  const perception::ObjectCandidate* best = nullptr;
  for (const auto& c : seg.objects) {
    if ((c.centroid_W - centre).head<2>().norm() > 0.5 * o.size_m.head<2>().norm() + 0.05) continue;
    if (!best || c.num_points > best->num_points) best = &c;
  }
  return best && !best->merged ? best : nullptr;
}

void PlaceAndAim(sim::World* world, const robots::ShellyParams& robot, const Pose2& pose,
                 const Eigen::Vector3d& target_W, const std::string& what) {
  world->SetBasePose(pose);
  const auto [pan, tilt] = robots::HeadLookAt(robot, pose.ToIsometry().inverse() * target_W);
  Command cmd;
  cmd.head_pan_rad = pan;
  cmd.head_tilt_rad = tilt;
  cmd.arm_rad = robots::ArmFoldVector(robot);
  world->ApplyCommand(cmd);
  if (world->Step(400) != sim::StepStatus::kOk) {
    throw std::runtime_error(what +
                             ": diverged while aiming the head: " + world->diverged_reason());
  }
  world->SetBasePose(pose);  // hold the pose exactly (no drive during the wait)
}

}  // namespace seekbench::eval
