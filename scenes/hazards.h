#pragma once
/// Hazards the prior map does not show, added to a generated home: closed doors (a leaf across
/// the opening), people standing in doorways and boxes on the floor. They test navigation
/// (replanning around what the base laser sees, another route, giving up with a reason).

#include "core/rng.h"
#include "scenes/generate.h"
#include "scenes/scene_spec.h"

namespace seekbench::scenes {

/// Adds `params`' hazards to `spec`. Named doors are closed first, then random other ones; a
/// person stands in a doorway that is still open, offset from its centre by up to a fifth of
/// its width; floor boxes (0.3-0.5 m across, 0.45-0.6 m tall, so the base laser sees them)
/// stand in open floor away from tables' approach sides, doors and the robot's start.
/// @throws std::invalid_argument for an unknown door name or more doors than the home has;
/// std::runtime_error (naming the seed) when a box finds no free spot.
void AddHazards(SceneSpec* spec, const HazardParams& params, Rng* rng);

}  // namespace seekbench::scenes
