#pragma once
/// `seekbench catalog grasps`: whether each catalog model can be grasped by an arm
/// (robots::ArmKind). Each model's seeded instance stands on a table of its own, with grasps
/// planned on its true surface (eval/episode/true_grasps.h).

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

}  // namespace seekbench::eval
