#include "eval/offline/catalog_grasps.h"

#include <algorithm>
#include <cmath>

#include "eval/episode/scene_to_map.h"
#include "eval/episode/true_grasps.h"
#include "scenes/catalog.h"
#include "scenes/generate.h"

namespace seekbench::eval {

std::vector<ModelGrasps> CatalogGrasps(const robots::ShellyParams& robot,
                                       const planning::GraspParams& params, std::uint64_t seed,
                                       const std::vector<std::string>& models) {
  std::vector<ModelGrasps> out;
  for (const auto& model : scenes::Catalog()) {
    if (!models.empty() && std::find(models.begin(), models.end(), model.name) == models.end()) {
      continue;
    }
    Rng rng = Rng(seed).Child(model.name);
    const scenes::SceneSpec spec = scenes::SingleObjectScene(model, 0.1, 0.0, &rng);
    const planning::OccupancyGrid grid(PriorMapFromScene(spec), planning::GridParams{});
    const planning::GraspPlan plan = TrueSurfaceGrasps(spec, spec.objects[0], grid, robot, params);
    ModelGrasps m;
    m.model = model.name;
    m.candidates = static_cast<int>(plan.candidates.size());
    m.ungraspable = plan.ungraspable;
    m.reason = plan.reason;
    if (!plan.candidates.empty()) {
      m.best_width_m = plan.candidates.front().site.width_m;
      m.best_pitch_rad = plan.candidates.front().site.pitch_rad;
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace seekbench::eval
