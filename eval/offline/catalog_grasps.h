#pragma once
/// `seekbench catalog grasps`: whether each catalog model can be grasped by an arm
/// (robots::ArmKind). Each model's seeded instance stands on a table of its own; grasps are
/// synthesized on its true surface (the visual mesh, sampled every few millimetres: no
/// camera) and planned as the agent plans them (planning/grasp_planner.h), with the base on
/// the free floor around the table.

#include <cstdint>
#include <string>
#include <vector>

#include "planning/grasp_planner.h"
#include "robots/shelly.h"
#include "scenes/catalog.h"
#include "scenes/scene_spec.h"

namespace seekbench::eval {

struct ModelGrasps {
  std::string model;
  int candidates{0};        // base poses with a grasp in reach
  bool ungraspable{false};  // no grasp fits the object at all
  std::string reason;       // why there is none
  double best_width_m{0};   // across the fingers, of the best candidate
  double best_pitch_rad{0};
};

/// Every catalog model (or those named) for `robot`'s arm, one seeded instance each.
std::vector<ModelGrasps> CatalogGrasps(const robots::ShellyParams& robot,
                                       const planning::GraspParams& params, std::uint64_t seed,
                                       const std::vector<std::string>& models = {});

/// The model's true surface at its place in `spec`, a point every `step_m` or closer.
std::vector<Eigen::Vector3d> SampledSurface(const scenes::CategoryModel& model,
                                            const scenes::ObjectInstance& o, double step_m);

}  // namespace seekbench::eval
