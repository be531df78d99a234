#pragma once
/// Writes a SceneSpec and the robot as one MJCF document.

#include <Eigen/Core>
#include <string>

#include "core/mjcf_model.h"
#include "robots/shelly.h"
#include "scenes/scene_spec.h"

namespace seekbench::scenes {

struct MjcfOptions {
  double timestep_s{0.002};
  int offscreen_width{640};  // the largest image any camera will render
  int offscreen_height{480};
  bool shadows{false};
  /// Lighting: the headlight and the ceiling light scaled by light_scale, the ceiling light
  /// shining along light_dir (training renders vary both).
  double light_scale{1.0};
  Eigen::Vector3d light_dir{0.2, 0.3, -1.0};
  /// -1: every object is a free body, simulated all the time. K >= 0: objects are kinematic
  /// (mocap) bodies that rest without costing physics, and K free "carrier" bodies take over
  /// the dynamics of the objects the robot comes near (sim::World swaps them in and out).
  int object_carriers{-1};
};

/// Model extent used for the near/far clip planes (MuJoCo scales them by it).
inline constexpr double kModelExtent_m = 10.0;
inline constexpr double kZnear_m = 0.05;
inline constexpr double kZfar_m = 50.0;

/// Names: objects are bodies "obj_<i>" with a visual mesh geom "obj_<i>_vis" (assets
/// obj_<i>.msh, obj_<i>.tex) and collision geoms "obj_<i>_col<k>"; tables are geoms
/// "table_<name>_top" (a round table's drawn disc is "table_<name>_disc"); carriers are bodies
/// "carrier_<k>" with geoms "carrier_<k>_<j>"; the fixed cameras are "overview" (top-down) and
/// "three_quarter".
MjcfModel ToMjcf(const SceneSpec& spec, const robots::ShellyParams& robot, const MjcfOptions& opt);

/// Writes `model` into `dir` as `xml_name` with its asset files beside it (created if need
/// be), so mj_loadXML and MuJoCo's viewers open it. Returns the XML's path.
/// @throws std::runtime_error if a file cannot be written.
std::string WriteMjcfFiles(const MjcfModel& model, const std::string& dir,
                           const std::string& xml_name);

}  // namespace seekbench::scenes
