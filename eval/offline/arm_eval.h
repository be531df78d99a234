#pragma once
/// `seekbench bench arm`: the arm's approach to a grasp on staged cluttered tabletops, planned
/// around what the camera saw (planning/arm_planner.h) side by side with straight joint
/// interpolation through the ready pose (the agent with plan_arm off). Each scene is one table
/// with a seeded graspable target and clutter; the robot looks as the agent does (from behind
/// the grasp pose, perception only), then both approaches run in physics from the same start,
/// and the simulator counts the arm's contacts with anything but the target.

#include <functional>
#include <string>
#include <vector>

#include "perception/inspect.h"
#include "planning/arm_planner.h"
#include "planning/grasp_planner.h"

namespace seekbench::eval {

struct ArmEvalParams {
  robots::ArmKind arm{robots::ArmKind::k4Dof};
  int scenes{30};
  unsigned long long seed{2024};
  int clutter{6};  // objects besides the target
  planning::ArmPlanParams plan;
  planning::ArmSceneParams scene;
  planning::GraspParams grasp;
  perception::InspectParams inspect;
  int camera_width{640}, camera_height{480};
  double straight_move_s{1.5};  // per waypoint of the straight approach (AgentParams::arm_move_s)
  double look_back_m{0.35};     // AgentParams::grasp_look_back_m
};

/// One staged scene.
struct ArmEvalSample {
  std::string target;  // its category
  bool feasible{false};
  std::string infeasible;  // why not: no base pose, unsegmented, the grasp or pre-grasp collides
  // The planned approach.
  std::string status;  // planning::ArmPlanStatusName
  bool direct{false};
  double plan_ms{0};
  double path_rad{0}, straight_rad{0};
  int waypoints{0};
  long long checks{0};
  int octree_leaves{0};
  // Executed in physics: the arm's contacts (distinct "other (arm part)" pairs) with anything
  // but the target, and how far the gripper ended from the grasp.
  std::vector<std::string> planned_contacts, straight_contacts;
  double planned_error_m{0}, straight_error_m{0};
  double planned_s{0}, straight_s{0};
};

struct ArmEvaluation {
  std::vector<ArmEvalSample> samples;
};

/// @param progress called after each scene with (done, total).
ArmEvaluation EvaluateArm(const ArmEvalParams& params,
                          const std::function<void(int, int)>& progress = {});

}  // namespace seekbench::eval
