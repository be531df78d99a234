#pragma once
/// Writes a SceneSpec and the robot as one MJCF document.

#include <string>

#include "robots/shelly.h"
#include "scenes/scene_spec.h"

namespace seekbench::scenes {

struct MjcfOptions {
  double timestep_s{0.002};
  int offscreen_width{640};  // the largest image any camera will render
  int offscreen_height{480};
  bool shadows{false};
};

/// Model extent used for the near/far clip planes (MuJoCo scales them by it).
inline constexpr double kModelExtent_m = 10.0;
inline constexpr double kZnear_m = 0.05;
inline constexpr double kZfar_m = 50.0;

/// Names: objects are bodies "obj_<i>" with a visual geom "obj_<i>_vis"; tables are geoms
/// "table_<name>_top"; the fixed cameras are "overview" (top-down) and "three_quarter".
std::string ToMjcf(const SceneSpec& spec, const robots::ShellyParams& robot,
                   const MjcfOptions& opt);

}  // namespace seekbench::scenes
