#include "eval/offline/completion_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "eval/offline/staged_view.h"
#include "robots/shelly.h"
#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "scenes/object_geometry.h"
#include "sim/sensors.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace {

// The closest point to `p` on triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct WorldMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
};

double DistanceToMesh(const Eigen::Vector3d& p, const WorldMesh& m) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : m.faces) {
    const Eigen::Vector3d q =
        ClosestOnTriangle(p, m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]);
    best = std::min(best, (q - p).squaredNorm());
  }
  return std::sqrt(best);
}

// Round about the vertical: the model's largest part is a cylinder, a revolve or a sphere with
// its axis up.
bool Rotational(const scenes::CategoryModel& model) {
  const scenes::PartModel* largest = nullptr;
  for (const auto& part : model.parts) {
    if (!largest || part.extent.prod() > largest->extent.prod()) largest = &part;
  }
  return largest && largest->axis == 'z' &&
         (largest->shape == "cylinder" || largest->shape == "revolve" ||
          largest->shape == "sphere");
}

}  // namespace

CompletionEvaluation EvaluateCompletion(
    const CompletionEvalParams& params,
    const std::function<void(int, int, const std::string&)>& progress) {
  const robots::ShellyParams robot;
  const Rng root(params.seed);
  std::vector<const scenes::CategoryModel*> models;
  if (params.categories.empty()) {
    for (const auto& m : scenes::Catalog()) models.push_back(&m);
  } else {
    for (const auto& c : params.categories) models.push_back(&scenes::FindCategory(c));
  }
  CompletionEvaluation out;
  int done = 0;
  for (const auto* model : models) {
    Rng rng = root.Child(model->name);
    for (int inst = 0; inst < params.instances_per_category; ++inst) {
      const scenes::SceneSpec spec = scenes::SingleObjectScene(*model, 0.1, 0.05, &rng);
      const scenes::Table& t = spec.tables[0];
      const scenes::ObjectInstance& obj = spec.objects[0];
      scenes::MjcfOptions opt;
      opt.offscreen_width = params.camera_width;
      opt.offscreen_height = params.camera_height;
      sim::World world(scenes::ToMjcf(spec, robot, opt), robot);
      sim::HeadCamera camera(world, robot, sim::GlBackend::kOsmesa, params.camera_width,
                             params.camera_height, sim::DepthNoiseParams{});
      // The true surface: the instance's visual mesh where the simulator holds the body.
      const sim::BodyPose body = world.Body(world.BodyId("obj_0"));
      const scenes::ObjectGeometry geometry = scenes::BuildObjectGeometry(*model, obj);
      WorldMesh truth;
      for (const auto& v : geometry.visual.vertices) {
        truth.vertices.push_back(body.position_W + body.orientation_W * v.cast<double>());
      }
      truth.faces = geometry.visual.faces;
      for (int v = 0; v < params.views_per_instance; ++v) {
        const Pose2 base = ViewPoseAround(t, obj.position_W.head<2>(), params.min_distance_m,
                                          params.max_distance_m, robot, &rng);
        const Eigen::Vector3d centre = obj.position_W + Eigen::Vector3d(0, 0, 0.5 * obj.size_m.z());
        PlaceAndAim(&world, robot, base, centre, "completion scene for " + model->name);
        Rng noise = rng.Child("noise" + std::to_string(inst) + "_" + std::to_string(v));
        const RgbdFrame frame = camera.Capture(world, &noise);
        const Eigen::Isometry3d X_WC = base.ToIsometry() * frame.X_BC;
        ++out.views;
        const perception::SegmentedView view =
            perception::SegmentView(frame, X_WC, RegionOf(t), params.inspect);
        const perception::ObjectCandidate* cluster = StagedObjectCluster(view.segmentation, obj);
        if (!cluster) {
          ++out.unsegmented;
          continue;
        }
        std::vector<Eigen::Vector3d> points;
        for (int i : cluster->point_indices) points.push_back(view.cloud.points[i].cast<double>());
        Rng completion_rng = rng.Child("completion");
        const auto start = std::chrono::steady_clock::now();
        const auto shapes =
            perception::CompleteShape(points, view.segmentation.plane_height_m, X_WC.translation(),
                                      params.completion, &completion_rng);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        if (shapes.empty()) {
          ++out.unsegmented;
          continue;
        }
        const perception::CompletedShape& best = shapes.front();
        CompletionSample s;
        s.category = model->name;
        s.rotational = Rotational(*model);
        s.diameter_m = obj.size_m.head<2>().maxCoeff();
        s.method = perception::CompletionMethodName(best.method);
        s.ms = ms;
        s.points = static_cast<int>(points.size());
        double sum = 0;
        for (const auto& p : best.points_W) sum += DistanceToMesh(p, truth);
        s.error_m = best.points_W.empty() ? NAN : sum / best.points_W.size();
        int covered = 0;
        for (const auto& tv : truth.vertices) {
          covered += perception::SurfaceDistance(best, tv) <= params.coverage_within_m;
        }
        s.coverage =
            truth.vertices.empty() ? 0.0 : static_cast<double>(covered) / truth.vertices.size();
        if (params.keep_points &&
            (out.samples.empty() || out.samples.back().category != model->name)) {
          s.camera_W = X_WC.translation();
          s.observed = points;
          s.completed = best.points_W;
          s.truth = truth.vertices;
        }
        out.samples.push_back(std::move(s));
      }
    }
    if (progress) progress(++done, static_cast<int>(models.size()), model->name);
  }
  return out;
}

}  // namespace seekbench::eval
