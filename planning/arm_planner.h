#pragma once
/// Collision-free arm motion in joint space (thesis ch. 6): OMPL plans between two arm
/// configurations against an ArmCollisionChecker (RRT-Connect by default, any of
/// ArmPlannerNames() by name), simplifies the path, and times it within the joint velocity and
/// acceleration limits (robots/shelly.h; each segment a rest-to-rest trapezoid). `seekbench bench
/// arm` measures it against straight joint interpolation. OMPL stays inside arm_planner.cc.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "planning/arm_collision.h"

namespace seekbench::planning {

/// The planners `ArmPlanParams::planner` may name.
const std::vector<std::string>& ArmPlannerNames();

struct ArmPlanParams {
  std::string planner{"RRTConnect"};
  // Budgets count configuration checks, not seconds, so that a path depends only on its inputs
  // and the seed, never on the machine's load (single-threaded planners; the PRM family checks
  // for a solution on a timer and is not reproducible).
  long long max_checks{40000};      // planning, before simplification
  long long simplify_checks{4000};  // the path simplifier's (0: keep the planner's path)
  double resolution_rad{0.02};      // motion checks: the largest joint step between samples
  bool direct_first{true};          // a free straight line is the path, unplanned
  std::uint32_t seed{1};            // OMPL's RNG is seeded before every call
  /// The robot's joint velocity and acceleration limits scaled by this.
  double speed_scale{1.0};
  /// speed_scale's factor while the hand holds an object: a carry at the full limits shakes a
  /// jar or a ball out of the fingers (GraspPhysicsTest on scene seeds 100..102: 16 of 21
  /// lifted objects held at 1, 19 at 1/1.5, 20 at 1/2, 21 at 1/3).
  double holding_speed_scale{0.33};
  /// These parameters for a path the arm follows holding an object.
  ArmPlanParams Holding() const {
    ArmPlanParams p = *this;
    p.speed_scale *= holding_speed_scale;
    return p;
  }
  template <class Archive>
  void Serialize(Archive* a) {
    a->VisitOneOf("planner", &planner, ArmPlannerNames());
    a->Visit("max_checks", &max_checks, 1LL, 100000000LL);
    a->Visit("simplify_checks", &simplify_checks, 0LL, 100000000LL);
    a->Visit("resolution_rad", &resolution_rad, 0.001, 0.5);
    a->Visit("direct_first", &direct_first);
    a->Visit("seed", &seed);
    a->Visit("speed_scale", &speed_scale, 0.01, 1.0);
    a->Visit("holding_speed_scale", &holding_speed_scale, 0.01, 1.0);
  }
};

enum class ArmPlanStatus { kOk, kStartInCollision, kGoalInCollision, kNoPath };
const char* ArmPlanStatusName(ArmPlanStatus s);

struct ArmPath {
  ArmPlanStatus status{ArmPlanStatus::kNoPath};
  std::vector<robots::ArmQ> waypoints;  // from start to goal
  std::vector<double> durations_s;      // one per segment
  double length_rad{0};                 // summed joint-space length
  double plan_ms{0};
  bool direct{false};   // the straight line was free
  std::string contact;  // at a blocked start or goal: the colliding pair
  long long checks{0};  // configurations checked
  bool ok() const { return status == ArmPlanStatus::kOk; }
  double duration_s() const;
};

/// A path from `from` to `to` that `checker` finds free (padded checks).
ArmPath PlanArmPath(const ArmCollisionChecker& checker, const robots::ArmQ& from,
                    const robots::ArmQ& to, const ArmPlanParams& params);

/// Each segment's duration: the slowest joint's rest-to-rest trapezoid within the robot's
/// limits times params.speed_scale.
std::vector<double> TimeArmPath(const std::vector<robots::ArmQ>& waypoints,
                                const robots::ShellyParams& robot, const ArmPlanParams& params);

}  // namespace seekbench::planning
