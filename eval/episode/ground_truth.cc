#include "eval/episode/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seekbench::eval {

std::optional<int> GroundTruth::TargetTable(const std::string& query) const {
  for (const auto& o : spec_.objects) {
    if (o.category == query) return o.table;
  }
  return std::nullopt;
}

sim::World& GroundTruth::World() const {
  if (!world_) throw std::logic_error("GroundTruth: no simulator to read the truth from");
  return *world_;
}

Pose2 GroundTruth::TruePose() const { return World().BasePose(); }

std::vector<planning::TrueObject> GroundTruth::ObjectsInView(
    const RgbdFrame& frame, const perception::TableRegion& table) const {
  const sim::World& world = World();
  const Eigen::Isometry3d X_CW = (world.BasePose().ToIsometry() * frame.X_BC).inverse();
  const CameraIntrinsics& K = frame.intrinsics;
  const double c = std::cos(table.yaw_rad), s = std::sin(table.yaw_rad);
  std::vector<planning::TrueObject> out;
  for (std::size_t i = 0; i < spec_.objects.size(); ++i) {
    const scenes::ObjectInstance& o = spec_.objects[i];
    const sim::BodyPose b = world.Body(world.BodyId("obj_" + std::to_string(i)));
    const Eigen::Vector3d& p = b.position_W;  // the bounding box's centre
    // Over the table's top.
    const Eigen::Vector2d d = p.head<2>() - table.center_W;
    const double u_t = c * d.x() + s * d.y(), v_t = -s * d.x() + c * d.y();
    if (std::abs(u_t) > 0.5 * table.length_m + 0.03 || std::abs(v_t) > 0.5 * table.width_m + 0.03 ||
        p.z() < table.height_m - 0.02 || p.z() > table.height_m + 0.6)
      continue;
    // In the image, and not behind something nearer.
    const Eigen::Vector3d p_C = X_CW * p;
    if (p_C.z() < 0.05) continue;
    const int u = static_cast<int>(std::lround(K.fx * p_C.x() / p_C.z() + K.cx));
    const int v = static_cast<int>(std::lround(K.fy * p_C.y() / p_C.z() + K.cy));
    if (u < 0 || v < 0 || u >= frame.depth.width || v >= frame.depth.height) continue;
    const float depth = frame.depth.at(u, v);
    const double half = 0.5 * o.size_m.maxCoeff();
    if (!std::isfinite(depth) || depth < p_C.z() - half - 0.03) continue;
    planning::TrueObject t;
    t.label = o.category;
    t.centroid_W = p;
    const Eigen::Vector3d x_axis = b.orientation_W * Eigen::Vector3d::UnitX();
    double yaw = std::atan2(x_axis.y(), x_axis.x());
    double major = o.size_m.x(), minor = o.size_m.y();
    if (minor > major) std::swap(major, minor), yaw += 0.5 * M_PI;
    t.extent_m = Eigen::Vector3d(major, minor, o.size_m.z());
    t.yaw_rad = WrapAngle(yaw);
    out.push_back(t);
  }
  return out;
}

bool GroundTruth::AttachToGripper() {
  sim::World& world = World();
  const int nearest = NearestToGripper(world, spec_, kMagicGraspReachM);
  if (nearest < 0) return false;
  world.AttachToGripper(nearest);
  return true;
}

void GroundTruth::ReleaseFromGripper() { World().DetachFromGripper(); }

int NearestToGripper(const sim::World& world, const scenes::SceneSpec& spec, double within_m) {
  const Eigen::Vector3d g = world.GripperPositionW();
  int nearest = -1;
  double best = within_m;
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    const double d = (world.Body(world.BodyId("obj_" + std::to_string(i))).position_W - g).norm();
    if (d < best) best = d, nearest = static_cast<int>(i);
  }
  return nearest;
}

}  // namespace seekbench::eval
