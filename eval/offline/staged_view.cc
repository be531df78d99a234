#include "eval/offline/staged_view.h"

#include <stdexcept>

namespace seekbench::eval {

perception::TableRegion RegionOf(const scenes::Table& t) {
  return perception::TableRegion::Of(t.pose, t.length_m, t.width_m, t.height_m);
}

void PlaceAndAim(sim::World* world, const robots::ShellyParams& robot, const Pose2& pose,
                 const Eigen::Vector3d& target_W, const std::string& what) {
  world->SetBasePose(pose);
  const auto [pan, tilt] = robots::HeadLookAt(robot, pose.ToIsometry().inverse() * target_W);
  Command cmd;
  cmd.head_pan_rad = pan;
  cmd.head_tilt_rad = tilt;
  cmd.arm_rad.assign(robot.arm_fold_rad.begin(), robot.arm_fold_rad.end());
  world->ApplyCommand(cmd);
  if (world->Step(400) != sim::StepStatus::kOk) {
    throw std::runtime_error(what +
                             ": diverged while aiming the head: " + world->diverged_reason());
  }
  world->SetBasePose(pose);  // hold the pose exactly (no drive during the wait)
}

}  // namespace seekbench::eval
