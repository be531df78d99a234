#pragma once
/// Scene generation from a seed. The thesis' two-room flat is the first layout; the
/// procedural apartment generator plugs in behind the same entry point.

#include <string>

#include "core/rng.h"
#include "scenes/scene_spec.h"

namespace seekbench::scenes {

struct SceneParams {
  std::string generator{"thesis_two_rooms"};
  int objects_per_table{3};        // 1..4
  double size_jitter{0.10};        // relative
  double color_jitter{0.05};       // per channel, in [0, 1] units
  double robot_clearance_m{0.45};  // start pose distance from walls and tables
};

/// The generators `Generate` knows.
const std::vector<std::string>& GeneratorNames();

/// Builds the scene `params.generator` names. Deterministic in (params, rng seed).
/// @throws std::invalid_argument for an unknown generator; std::runtime_error (naming the seed)
/// when a valid layout cannot be produced.
SceneSpec Generate(const SceneParams& params, Rng* rng);

/// Thesis ch. 4 Fig. 8 / ch. 9: two rooms of a 65 m^2 flat joined by a door, tables A-E
/// holding tools, tech gadgets, office supplies, kitchen utensils and toys.
SceneSpec ThesisTwoRooms(const SceneParams& params, Rng* rng);

/// Places `count` instances from `group` on `table_index` without overlap (5 cm gaps).
void PlaceObjectsOnTable(SceneSpec* spec, int table_index, const std::string& group, int count,
                         const SceneParams& params, Rng* rng);

/// A collision-free start pose for the robot inside some room.
Pose2 SampleRobotStart(const SceneSpec& spec, double clearance_m, double robot_radius_m, Rng* rng);

}  // namespace seekbench::scenes
