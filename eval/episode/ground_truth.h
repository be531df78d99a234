#pragma once
/// The simulator's ground truth behind the Privileged interface (planning/privileged.h): the
/// target's table for a policy that declares it (recorded as "ground_truth_container"), and the
/// scenario's `privileges` swaps (the true base pose, the true objects in a frame's view, the
/// magic grasp).

#include "planning/privileged.h"
#include "scenes/scene_spec.h"
#include "sim/world.h"

namespace seekbench::eval {

class GroundTruth final : public planning::Privileged {
 public:
  /// The magic grasp's reach: an object's centre this near the gripper frame's origin (between
  /// the finger tips) is attached (Habitat's default grasp distance).
  static constexpr double kMagicGraspReachM = 0.15;

  /// `world` may be null where only TargetTable is asked.
  GroundTruth(const scenes::SceneSpec& spec, sim::World* world) : spec_(spec), world_(world) {}
  std::optional<int> TargetTable(const std::string& query) const override;
  Pose2 TruePose() const override;
  /// The objects whose centre lies over the table's top, projects into the image and is not
  /// hidden: the frame's depth there reaches the object (within its half size and 3 cm). The
  /// camera's true pose is the base's true pose now and the frame's camera-in-base transform.
  std::vector<planning::TrueObject> ObjectsInView(
      const RgbdFrame& frame, const perception::TableRegion& table) const override;
  /// The object whose centre is nearest the gripper, within kMagicGraspReachM.
  bool AttachToGripper() override;
  void ReleaseFromGripper() override;

 private:
  sim::World& World() const;
  const scenes::SceneSpec& spec_;
  sim::World* world_;
};

/// The object whose centre is nearest the gripper frame's origin, if nearer than `within_m`;
/// else -1.
int NearestToGripper(const sim::World& world, const scenes::SceneSpec& spec, double within_m);

}  // namespace seekbench::eval
