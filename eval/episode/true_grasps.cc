#include "eval/episode/true_grasps.h"

#include <algorithm>
#include <cmath>

#include "planning/grasp_synthesis.h"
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

planning::GraspPlan TrueSurfaceGrasps(const scenes::SceneSpec& spec,
                                      const scenes::ObjectInstance& o,
                                      const planning::OccupancyGrid& grid,
                                      const robots::ShellyParams& robot,
                                      const planning::GraspParams& params) {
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
  target.points_W = planning::VoxelDownsample(
      SampledSurface(scenes::FindCategory(o.category), o, 0.5 * params.voxel_m), params.voxel_m);
  return planning::PlanGrasps(target, grid, robot, spec.robot_start.position(), params);
}

}  // namespace seekbench::eval
