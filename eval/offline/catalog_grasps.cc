#include "eval/offline/catalog_grasps.h"

#include <algorithm>
#include <cmath>

#include "eval/episode/scene_to_map.h"
#include "planning/grasp_synthesis.h"
#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/object_geometry.h"

namespace seekbench::eval {

std::vector<Eigen::Vector3d> SampledSurface(const scenes::CategoryModel& model,
                                            const scenes::ObjectInstance& o, double step_m) {
  const scenes::ObjectGeometry g = scenes::BuildObjectGeometry(model, o);
  // The body frame's origin is the bounding box's centre; the instance stands on its bottom.
  const Eigen::Isometry3d X_WO =
      Eigen::Translation3d(o.position_W + Eigen::Vector3d(0, 0, 0.5 * o.size_m.z())) *
      Eigen::AngleAxisd(o.yaw_rad, Eigen::Vector3d::UnitZ());
  std::vector<Eigen::Vector3d> out;
  for (const auto& f : g.visual.faces) {
    const Eigen::Vector3d a = g.visual.vertices[f[0]].cast<double>();
    const Eigen::Vector3d b = g.visual.vertices[f[1]].cast<double>();
    const Eigen::Vector3d c = g.visual.vertices[f[2]].cast<double>();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / step_m)));
    // Barycentric grid: n + 1 points along each edge.
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
        out.push_back(X_WO * (a + u * (b - a) + v * (c - a)));
      }
    }
  }
  return out;
}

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
    const scenes::ObjectInstance& o = spec.objects[0];
    const planning::OccupancyGrid grid(PriorMapFromScene(spec), planning::GridParams{});
    planning::GraspTarget target;
    target.centroid_W = o.position_W + Eigen::Vector3d(0, 0, 0.5 * o.size_m.z());
    target.footprint_m = o.size_m.head<2>();
    target.yaw_rad = o.yaw_rad;
    if (target.footprint_m.y() > target.footprint_m.x()) {
      std::swap(target.footprint_m.x(), target.footprint_m.y());
      target.yaw_rad += M_PI / 2;
    }
    target.top_z_m = o.position_W.z() + o.size_m.z();
    target.height_m = o.size_m.z();
    target.points_W =
        planning::VoxelDownsample(SampledSurface(model, o, 0.5 * params.voxel_m), params.voxel_m);
    const planning::GraspPlan plan =
        planning::PlanGrasps(target, grid, robot, spec.robot_start.position(), params);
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
