#pragma once
/// Staging a view offline (training, perception evaluation): the robot put at a pose with its
/// head aimed at a point, as the agent would have driven and looked.

#include <string>

#include "core/rng.h"
#include "perception/tabletop.h"
#include "robots/shelly.h"
#include "scenes/scene_spec.h"
#include "sim/world.h"

namespace seekbench::eval {

/// The table as the prior map gives it to perception.
perception::TableRegion RegionOf(const scenes::Table& t);

/// A base pose `min_m`..`max_m` from the object at `object_xy` on a random bearing, outside
/// table `t` with 5 cm to spare, facing the object (50 draws at most; the last one stands).
Pose2 ViewPoseAround(const scenes::Table& t, const Eigen::Vector2d& object_xy, double min_m,
                     double max_m, const robots::ShellyParams& robot, Rng* rng);

/// The cluster of staged object `o` in `seg`: the largest whose centroid lies within the
/// object's half footprint diagonal (and 5 cm) of its true centre, or null (none, or it merged
/// with another). Offline staging only: it knows where the object is.
const perception::ObjectCandidate* StagedObjectCluster(const perception::TabletopResult& seg,
                                                       const scenes::ObjectInstance& o);

/// Places the base at `pose`, aims the head at `target_W` with the arm folded, lets the head
/// settle, and holds the pose exactly. @throws std::runtime_error naming `what` on divergence.
void PlaceAndAim(sim::World* world, const robots::ShellyParams& robot, const Pose2& pose,
                 const Eigen::Vector3d& target_W, const std::string& what);

}  // namespace seekbench::eval
