#include "eval/train_objects.h"

#include <cmath>
#include <stdexcept>

#include "perception/cloud.h"
#include "perception/recognizer.h"
#include "perception/tabletop.h"
#include "robots/shelly.h"
#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "sim/sensors.h"
#include "sim/world.h"

namespace seekbench::eval {

perception::ObjectModelDb TrainObjectModels(
    const TrainParams& params, const std::function<void(int, int, const std::string&)>& progress) {
  const robots::ShellyParams robot;
  const Rng root(params.seed);
  perception::ObjectModelDb db;
  db.provenance = "seekbench train objects: seed " + std::to_string(params.seed) + ", " +
                  std::to_string(params.instances_per_category) + " instances x " +
                  std::to_string(params.views_per_instance) + " views, " +
                  std::to_string(params.camera_width) + "x" + std::to_string(params.camera_height);
  const auto& catalog = scenes::Catalog();
  const sim::GlBackend backend = sim::ParseGlBackend(params.render_backend);
  int done = 0;
  for (const auto& model : catalog) {
    Rng rng = root.Child(model.name);
    std::vector<perception::ObjectFeatures> samples;
    for (int inst = 0; inst < params.instances_per_category; ++inst) {
      const scenes::SceneSpec spec = scenes::SingleObjectScene(model, 0.1, 0.05, &rng);
      const scenes::Table& t = spec.tables[0];
      scenes::MjcfOptions opt;
      opt.offscreen_width = params.camera_width;
      opt.offscreen_height = params.camera_height;
      sim::World world(scenes::ToMjcf(spec, robot, opt), robot);
      sim::HeadCamera camera(world, robot, backend, params.camera_width, params.camera_height, {});
      // Views until views_per_instance of them segment the object, at most three times as
      // many; views after the first round come closer (small objects at low resolution).
      int segmented = 0;
      for (int v = 0; v < 3 * params.views_per_instance && segmented < params.views_per_instance;
           ++v) {
        // An approach pose on either long side, 0.6-0.9 m from the edge, offset along it.
        const double side = rng.Uniform(0, 1) < 0.5 ? 1.0 : -1.0;
        const double dist = 0.5 * t.width_m + (v < params.views_per_instance
                                                   ? rng.Uniform(0.6, 0.9)
                                                   : rng.Uniform(0.35, 0.55));
        const Pose2 base{3.0 + rng.Uniform(-0.3, 0.3), 3.0 + side * dist, -side * M_PI / 2};
        world.SetBasePose(base);
        const Eigen::Vector3d target_B =
            base.ToIsometry().inverse() * Eigen::Vector3d(3.0, 3.0, t.height_m);
        const auto [pan, tilt] = robots::HeadLookAt(robot, target_B);
        Command cmd;
        cmd.head_pan_rad = pan;
        cmd.head_tilt_rad = tilt;
        cmd.arm_rad.assign(robot.arm_fold_rad.begin(), robot.arm_fold_rad.end());
        world.ApplyCommand(cmd);
        if (world.Step(400) != sim::StepStatus::kOk) {
          throw std::runtime_error("training scene for " + model.name +
                                   " diverged: " + world.diverged_reason());
        }
        world.SetBasePose(base);  // hold the pose exactly (no drive during the wait)
        Rng noise = rng.Child("noise" + std::to_string(v));
        const RgbdFrame frame = camera.Capture(world, &noise);
        const PointCloud cloud = perception::DepthToCloud(frame, base.ToIsometry() * frame.X_BC, 2);
        perception::TableRegion region;
        region.center_W = t.pose.position();
        region.length_m = t.length_m;
        region.width_m = t.width_m;
        region.height_m = t.height_m;
        const auto seg = perception::SegmentTabletop(cloud, region, perception::TabletopParams{});
        const perception::ObjectCandidate* best = nullptr;
        for (const auto& c : seg.objects) {
          if (!best || c.num_points > best->num_points) best = &c;
        }
        if (best) {
          samples.push_back(perception::FeaturesOf(*best));
          ++segmented;
        }
      }
    }
    if (samples.empty())
      throw std::runtime_error("training: no view of " + model.name + " segmented");
    db.models.push_back(perception::FitModel(model.name, samples));
    if (progress) progress(++done, static_cast<int>(catalog.size()), model.name);
  }
  return db;
}

}  // namespace seekbench::eval
