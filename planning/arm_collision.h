#pragma once
/// What the arm must not touch, and the check that it does not (thesis ch. 6: arm motion that
/// avoids the table, the neighbours and whatever else the camera saw). Obstacles come from
/// perception only: the table's top from its plane and hull, every other segmented object as
/// its box, and the rest of the observed depth as an octree (FCL's OcTree over octomap). The
/// robot's own base, torso and laser housing are checked against the forearm and hand, and an
/// object the hand holds moves with it; depth points on the robot itself are no obstacle
/// (DropOwnPoints). FCL and octomap stay inside arm_collision.cc.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "robots/shelly.h"

namespace seekbench::perception {
struct SegmentedView;
struct TableRegion;
}  // namespace seekbench::perception

namespace seekbench::planning {

/// Obstacles in the world frame as the robot estimates it.
struct ArmObstacles {
  struct Box {
    Eigen::Isometry3d X_W{Eigen::Isometry3d::Identity()};
    Eigen::Vector3d half{0, 0, 0};
    std::string name;
  };
  /// A vertical prism over a convex polygon (the table's top).
  struct Prism {
    std::vector<Eigen::Vector2d> polygon_W;
    double bottom_z_m{0}, top_z_m{0};
    std::string name;
  };
  std::vector<Box> boxes;
  std::vector<Prism> prisms;
  std::vector<Eigen::Vector3d> points_W;  // the rest of the depth, for the octree
  double octree_resolution_m{0.02};
};

struct ArmSceneParams {
  double table_thickness_m{0.04};   // the top's slab under the plane
  double plane_band_m{0.025};       // points this close above the plane are the slab's
  double neighbour_margin_m{0.01};  // each segmented neighbour's box grown by this
  double target_margin_m{0.03};     // depth points this close to the target's box are its
  double min_point_z_m{0.05};       // the floor's points are left out
  double octree_resolution_m{0.02};
  double padding_m{0.02};         // the arm's shapes grown in free motion (ArmCollisionChecker)
  double complete_within_m{0.3};  // neighbours this close to the target are completed
  double own_margin_m{0.02};  // depth points this close to the robot's own arm (beyond the
                              // padding and an octree cell) are its: the base's shift, noise
  /// How near the robot a depth point is its own (DropOwnPoints): own_margin_m grown by what
  /// the checks add, the padding and an octree cell's half-diagonal (a point's cell reaches
  /// that much closer than the point).
  double OwnPointsMargin() const {
    return own_margin_m + padding_m + 0.5 * std::sqrt(3.0) * octree_resolution_m;
  }
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("table_thickness_m", &table_thickness_m, 0.0, 0.5);
    a->Visit("plane_band_m", &plane_band_m, 0.0, 0.2);
    a->Visit("neighbour_margin_m", &neighbour_margin_m, 0.0, 0.2);
    a->Visit("target_margin_m", &target_margin_m, 0.0, 0.3);
    a->Visit("min_point_z_m", &min_point_z_m, 0.0, 2.0);
    a->Visit("octree_resolution_m", &octree_resolution_m, 0.005, 0.2);
    a->Visit("padding_m", &padding_m, 0.0, 0.2);
    a->Visit("complete_within_m", &complete_within_m, 0.0, 5.0);
    a->Visit("own_margin_m", &own_margin_m, 0.0, 0.2);
  }
};

/// The obstacles of a segmented view (perception/inspect.h) for grasping object
/// `target` of view.segmentation.objects (-1: none; every object is an obstacle): the table's
/// top, the other objects' boxes, and the view's cloud but for the target's points, the
/// plane's band inside the hull, the neighbours' boxes and the floor.
/// With `region`, the map's table (perception/tabletop.h) at the measured plane is a part of
/// the top too: the camera close to a table does not see its near edge. With the camera's
/// position and an RNG, the neighbours within complete_within_m of the target are completed
/// (perception/shape_completion.h) and their closed surfaces join the octree: a box around what
/// the camera saw misses an object's far side.
ArmObstacles ObstaclesFromView(const perception::SegmentedView& view, int target,
                               const ArmSceneParams& params,
                               const perception::TableRegion* region = nullptr,
                               const Eigen::Vector3d* camera_W = nullptr, Rng* rng = nullptr);

/// Leaves out of obstacles->points_W what lies within `margin_m` of the robot's own body and
/// arm at `q` (its fingers `gripper_m` from the middle), the robot standing at `base_W`: the
/// head camera looking down at a table sees the hand and forearm held aside, and they are no
/// obstacle to themselves. Returns how many points were left out.
int DropOwnPoints(ArmObstacles* obstacles, const robots::ShellyParams& robot, const Pose2& base_W,
                  const robots::ArmQ& q, double gripper_m, double margin_m);

class ArmCollisionChecker;

/// Whether every segment of `path` is free, checked exactly every `step_rad`; else the first
/// contact in `contact` (if given).
bool PathFree(const ArmCollisionChecker& checker, const std::vector<robots::ArmQ>& path,
              double step_rad, std::string* contact = nullptr);

/// Checks arm configurations of a robot standing at `base_W` against `obstacles` and its own
/// body. Arm shapes are grown by `padding_m` in padded checks (free motion: cover what the
/// motion's samples step over), not in exact ones (the approach to a grasp).
class ArmCollisionChecker {
 public:
  ArmCollisionChecker(const robots::ShellyParams& robot, const Pose2& base_W,
                      const ArmObstacles& obstacles, double padding_m = 0.01);
  ~ArmCollisionChecker();
  ArmCollisionChecker(const ArmCollisionChecker&) = delete;
  ArmCollisionChecker& operator=(const ArmCollisionChecker&) = delete;

  /// The fingers' opening (each from the middle) for the checks that follow.
  void SetGripper(double gripper_m);
  /// An object held in the hand: a box at `X_GO` in the gripper frame; it must clear the
  /// obstacles and the robot's body.
  void AttachBox(const Eigen::Isometry3d& X_GO, const Eigen::Vector3d& half);
  void DetachBox();
  /// Checks that follow leave out the hand and fingers (the way in to a grasp: they go to the
  /// object, the arm behind them must not).
  void SetArmOnly(bool arm_only);
  /// The robot standing at `base_W` for the checks that follow (the obstacles stay).
  void SetBase(const Pose2& base_W);

  bool Free(const robots::ArmQ& q, bool padded = true) const;
  /// "<arm part> - <obstacle>" of the first collision at `q`, or "" when free.
  std::string Contact(const robots::ArmQ& q, bool padded = true) const;
  /// Whether joint interpolation from `a` to `b`, sampled every `step_rad` (largest joint
  /// change), stays free.
  bool SegmentFree(const robots::ArmQ& a, const robots::ArmQ& b, double step_rad,
                   bool padded = true) const;

  const robots::ShellyParams& robot() const;
  /// Configurations checked since construction.
  long long checks() const;
  /// Occupied octree leaves.
  int octree_leaves() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace seekbench::planning
