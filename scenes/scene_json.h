#pragma once
/// SceneSpec as JSON (scene.json of `seekbench scene preview`): byte-identical for the same
/// parameters and seed.

#include <string>

#include "scenes/scene_spec.h"

namespace seekbench::scenes {

std::string SceneToJson(const SceneSpec& spec);

}  // namespace seekbench::scenes
