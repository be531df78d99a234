#include "eval/offline/train_recognizer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/code_version.h"
#include "eval/episode/models.h"
#include "eval/offline/perception_eval.h"
#include "eval/offline/staged_view.h"
#include "perception/cloud.h"
#include "robots/shelly.h"
#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "sim/sensors.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace {

std::string HomesProvenance(const TrainParams& p) {
  if (p.homes.empty()) return "";
  std::string out = ", homes";
  for (const auto& h : p.homes) {
    out += " " + h.scenario.name + " (" + ScenarioHash(h.scenario).substr(0, 12) + ") seeds";
    // Runs of consecutive seeds as a..b.
    for (std::size_t i = 0; i < h.seeds.size();) {
      std::size_t j = i;
      while (j + 1 < h.seeds.size() && h.seeds[j + 1] == h.seeds[j] + 1) ++j;
      out += " " + std::to_string(h.seeds[i]) + (j > i ? ".." + std::to_string(h.seeds[j]) : "");
      i = j + 1;
    }
  }
  return out + ", " + std::to_string(p.home_views_per_table) + " views per table";
}

// The views of the homes' objects: per rendered view around a table, each object's best
// cluster if it matches (IoU >= 0.5), labelled with the object's category.
void AddHomeViews(const TrainParams& params, const TrainParams::Homes& homes, long long seed,
                  std::vector<perception::LabelledView>* views) {
  PerceptionEvalParams p;
  p.views_per_table = params.home_views_per_table;
  p.inspect = homes.scenario.agent.inspect;
  for (const PerceptionView& view : RenderPerceptionViews(homes.scenario, {seed}, p)) {
    const perception::SegmentedView sv =
        perception::SegmentView(view.frame, view.X_WC, view.region, p.inspect);
    for (const ViewMatch::Object& m : MatchView(view, sv, p.min_visible_points).objects) {
      const std::string& label = view.objects[m.object].category;
      if (m.iou < p.match_iou || (!params.categories.empty() &&
                                  std::find(params.categories.begin(), params.categories.end(),
                                            label) == params.categories.end()))
        continue;
      perception::ObjectFeatures f =
          perception::ComputeFeatures(sv.cloud, sv.segmentation.objects[m.cluster],
                                      view.X_WC.translation(), view.frame.rgb, params.features);
      if (!f.vfh.empty() && !f.appearance.empty()) views->push_back({label, std::move(f)});
    }
  }
}

}  // namespace

std::string TrainProvenance(const TrainParams& p) {
  std::string cats;
  for (const auto& c : p.categories) cats += (cats.empty() ? "" : ",") + c;
  return "seekbench train recognizer: seed " + std::to_string(p.seed) + ", " +
         std::to_string(p.instances_per_category) + " instances x " +
         std::to_string(p.views_per_instance) + " views, " + std::to_string(p.camera_width) + "x" +
         std::to_string(p.camera_height) + ", categories " + (cats.empty() ? "all" : cats) +
         HomesProvenance(p) + ", code " + std::string(CodeVersion());
}

std::vector<std::string> TrainingHomeNames(const TrainParams& p) {
  std::vector<std::string> out;
  for (const auto& h : p.homes)
    for (long long seed : h.seeds) out.push_back(TrainingHomeName(h.scenario.name, seed));
  return out;
}

perception::Recognizer TrainRecognizer(
    const TrainParams& params, const std::function<void(int, int, const std::string&)>& progress) {
  const robots::ShellyParams robot;
  const Rng root(params.seed);
  const sim::GlBackend backend = sim::ParseGlBackend(params.render_backend);
  std::vector<const scenes::CategoryModel*> models;
  if (params.categories.empty()) {
    for (const auto& m : scenes::Catalog()) models.push_back(&m);
  } else {
    for (const auto& c : params.categories) models.push_back(&scenes::FindCategory(c));
  }
  for (const auto& h : params.homes)
    for (long long seed : h.seeds)
      if (seed < 100)
        throw std::invalid_argument("training homes: seed " + std::to_string(seed) + " of " +
                                    h.scenario.name +
                                    " is an evaluation seed (train on seeds 100 and up)");
  std::vector<perception::LabelledView> views;
  int done = 0;
  int total = static_cast<int>(models.size());
  for (const auto& h : params.homes) total += static_cast<int>(h.seeds.size());
  for (const auto* model : models) {
    Rng rng = root.Child(model->name);
    int segmented_total = 0;
    for (int inst = 0; inst < params.instances_per_category; ++inst) {
      const scenes::SceneSpec spec = scenes::SingleObjectScene(*model, 0.1, 0.05, &rng);
      const scenes::Table& t = spec.tables[0];
      const scenes::ObjectInstance& obj = spec.objects[0];
      // Lighting varies per instance; every third instance at 640x480 or more is seen at half
      // resolution (the crop's HOG then sees fewer pixels, as from farther away).
      scenes::MjcfOptions opt;
      opt.light_scale = rng.Uniform(0.6, 1.3);
      opt.light_dir = Eigen::Vector3d(rng.Uniform(-0.5, 0.5), rng.Uniform(-0.5, 0.5), -1.0);
      const bool half = inst % 3 == 2 && params.camera_width >= 640;
      const int width = half ? params.camera_width / 2 : params.camera_width;
      const int height = half ? params.camera_height / 2 : params.camera_height;
      opt.offscreen_width = width;
      opt.offscreen_height = height;
      sim::World world(scenes::ToMjcf(spec, robot, opt), robot);
      sim::HeadCamera camera(world, robot, backend, width, height, {});
      const perception::TableRegion region = RegionOf(t);
      // Views until views_per_instance of them segment the object, at most three times as many.
      int segmented = 0;
      for (int v = 0; v < 3 * params.views_per_instance && segmented < params.views_per_instance;
           ++v) {
        // A base pose on a random bearing from the object; views after the first round come
        // closer (small or flat objects at low resolution).
        const double max_m = v < params.views_per_instance
                                 ? params.max_distance_m
                                 : 0.5 * (params.min_distance_m + params.max_distance_m);
        const Pose2 base =
            ViewPoseAround(t, obj.position_W.head<2>(), params.min_distance_m, max_m, robot, &rng);
        PlaceAndAim(&world, robot, base,
                    obj.position_W + Eigen::Vector3d(0, 0, 0.5 * obj.size_m.z()),
                    "training scene for " + model->name);
        Rng noise = rng.Child("noise" + std::to_string(v));
        const RgbdFrame frame = camera.Capture(world, &noise);
        const Eigen::Isometry3d X_WC = base.ToIsometry() * frame.X_BC;
        const perception::SegmentedView view =
            perception::SegmentView(frame, X_WC, region, params.inspect);
        const auto& seg = view.segmentation;
        const PointCloud& cloud = view.cloud;
        // The cluster of the object (training may know where it is).
        const perception::ObjectCandidate* best = StagedObjectCluster(seg, obj);
        if (!best) continue;
        perception::ObjectFeatures f = perception::ComputeFeatures(cloud, *best, X_WC.translation(),
                                                                   frame.rgb, params.features);
        if (f.vfh.empty() || f.appearance.empty()) continue;
        views.push_back({model->name, std::move(f)});
        ++segmented;
      }
      segmented_total += segmented;
    }
    if (segmented_total == 0)
      throw std::runtime_error("training: no view of " + model->name + " segmented");
    if (progress) progress(++done, total, model->name);
  }
  for (const auto& h : params.homes) {
    for (long long seed : h.seeds) {
      AddHomeViews(params, h, seed, &views);
      if (progress) progress(++done, total, h.scenario.name + " seed " + std::to_string(seed));
    }
  }
  return perception::Recognizer::Train(views, params.features, params.forest,
                                       TrainProvenance(params), TrainingHomeNames(params));
}

}  // namespace seekbench::eval
