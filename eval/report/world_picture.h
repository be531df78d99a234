#pragma once
/// A picture of the agent's world model (planning/world_model.h) drawn on the home's
/// footprint, to sit beside the top-down map: rooms and doors (`connects`), tables, the
/// objects the robot recognized (`on` their table), tables it searched, where its policy
/// believed the sought object was (`believed_at`), and the robot where it believes it is.

#include <string>

#include "planning/world_model.h"
#include "scenes/scene_spec.h"

namespace seekbench::eval {

/// Writes a PNG (atomically). `footprint` only sets the frame. @throws std::runtime_error.
void WriteWorldModelPicture(const planning::WorldModel& wm, const scenes::Rect& footprint,
                            const std::string& title, const std::string& path);

}  // namespace seekbench::eval
