#include "eval/offline/arm_eval.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "eval/episode/scene_to_map.h"
#include "eval/offline/staged_view.h"
#include "planning/behaviours.h"
#include "planning/occupancy_grid.h"
#include "robots/shelly.h"
#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "sim/sensors.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace {

using planning::ArmMotion;

// The base at `pose`, the head at `aim_W`, the arm aside; settled.
void Stand(sim::World* world, const robots::ShellyParams& robot, const Pose2& pose,
           const Eigen::Vector3d& aim_W) {
  world->SetBasePose(pose);
  const auto [pan, tilt] = robots::HeadLookAt(robot, pose.ToIsometry().inverse() * aim_W);
  Command cmd;
  cmd.head_pan_rad = pan;
  cmd.head_tilt_rad = tilt;
  const auto aside = planning::ArmAsidePose(robot);
  cmd.arm_rad.assign(aside.begin(), aside.end());
  cmd.gripper_m = robot.gripper_max_m;
  world->ApplyCommand(cmd);
  if (world->Step(600) != sim::StepStatus::kOk) {
    throw std::runtime_error("arm bench: diverged while standing: " + world->diverged_reason());
  }
  world->SetBasePose(pose);
}

struct Execution {
  std::vector<std::string> contacts;
  double error_m{0};
  double seconds{0};
};

// Runs `moves` from the arm aside at `base` in a fresh world of `mjcf`, head aimed at `aim_W`.
Execution Execute(const MjcfModel& mjcf, const robots::ShellyParams& robot, const Pose2& base,
                  const Eigen::Vector3d& aim_W, const std::vector<ArmMotion::Move>& moves,
                  const Eigen::Vector3d& grasp_W, int target_body_name_index, double settle_s) {
  sim::World world(mjcf, robot);
  Stand(&world, robot, base, aim_W);
  const int target = world.BodyId("obj_" + std::to_string(target_body_name_index));
  const auto [pan, tilt] = robots::HeadLookAt(robot, base.ToIsometry().inverse() * aim_W);
  ArmMotion arm;
  const double t0 = world.time_s();
  arm.Start(moves, planning::ArmAsidePose(robot), robot.gripper_max_m, t0);
  const int per_tick = std::max(1, static_cast<int>(std::lround(0.02 / world.timestep_s())));
  std::set<std::string> contacts;
  for (;;) {
    Command cmd;
    cmd.head_pan_rad = pan;
    cmd.head_tilt_rad = tilt;
    const bool done = arm.Tick(world.time_s(), settle_s, &cmd);
    world.ApplyCommand(cmd);
    if (world.Step(per_tick) != sim::StepStatus::kOk) {
      throw std::runtime_error("arm bench: diverged: " + world.diverged_reason());
    }
    for (const auto& c : world.ArmContactNames(target)) contacts.insert(c);
    if (done || world.time_s() - t0 > 120.0) break;
  }
  Execution e;
  e.contacts.assign(contacts.begin(), contacts.end());
  e.error_m = (world.GripperPositionW() - grasp_W).norm();
  e.seconds = world.time_s() - t0;
  return e;
}

// Graspable targets: their narrow side fits the open gripper, standing at least 4 cm tall.
std::vector<const scenes::CategoryModel*> Targets(double opening_m) {
  std::vector<const scenes::CategoryModel*> out;
  for (const auto& m : scenes::Catalog()) {
    const double narrow = std::min(m.nominal_size_m.x(), m.nominal_size_m.y());
    if (narrow <= 0.85 * opening_m && m.nominal_size_m.z() >= 0.04 &&
        m.nominal_size_m.head<2>().maxCoeff() <= 0.3) {
      out.push_back(&m);
    }
  }
  return out;
}

}  // namespace

ArmEvaluation EvaluateArm(const ArmEvalParams& params,
                          const std::function<void(int, int)>& progress) {
  robots::ShellyParams robot;
  robot.arm = params.arm;
  const double opening = planning::GripperOpening(robot, params.grasp);
  const auto targets = Targets(opening);
  const Rng root(params.seed);
  ArmEvaluation out;
  for (int i = 0; i < params.scenes; ++i) {
    Rng rng = root.Child("scene" + std::to_string(i));
    const scenes::CategoryModel& model = *targets[rng.UniformInt(0, targets.size() - 1)];
    scenes::SceneSpec spec = scenes::SingleObjectScene(model, 0.1, 0.05, &rng);
    // The target within reach of the table's near long side (the robot starts on that side).
    spec.objects[0].position_W.head<2>() = Eigen::Vector2d(
        3.0 + rng.Uniform(-0.3, 0.3), 3.0 - 0.5 * spec.tables[0].width_m + rng.Uniform(0.08, 0.2));
    const auto& catalog = scenes::Catalog();
    for (int k = 0; k < params.clutter; ++k) {
      const scenes::CategoryModel& c = catalog[rng.UniformInt(0, catalog.size() - 1)];
      if (c.nominal_size_m.head<2>().maxCoeff() > 0.3) continue;
      scenes::ObjectInstance o = scenes::SampleInstance(c, 0.1, 0.05, &rng);
      o.table = 0;
      o.name = c.name + "_" + std::to_string(spec.objects.size());
      if (scenes::TryPlaceOnTable(spec.tables[0], spec.objects, &o, &rng)) {
        spec.objects.push_back(o);
      }
    }
    ArmEvalSample s;
    s.target = model.name;
    const scenes::Table& table = spec.tables[0];
    const scenes::ObjectInstance& obj = spec.objects[0];
    scenes::MjcfOptions opt;
    opt.offscreen_width = params.camera_width;
    opt.offscreen_height = params.camera_height;
    const MjcfModel xml = scenes::ToMjcf(spec, robot, opt);
    sim::World world(xml, robot);
    sim::HeadCamera camera(world, robot, sim::GlBackend::kOsmesa, params.camera_width,
                           params.camera_height, sim::DepthNoiseParams{});
    const planning::OccupancyGrid grid(PriorMapFromScene(spec), planning::GridParams{});
    const Eigen::Vector3d aim = obj.position_W + Eigen::Vector3d(0, 0, 0.5 * obj.size_m.z());
    // A look from a view pose, then base poses for the grasp from what it saw.
    Eigen::Isometry3d near_camera = Eigen::Isometry3d::Identity();  // X_WC of the last look
    auto look = [&](const Pose2& pose, perception::SegmentedView* view) {
      Stand(&world, robot, pose, aim);
      Rng noise = rng.Child("noise");
      const RgbdFrame frame = camera.Capture(world, &noise);
      near_camera = pose.ToIsometry() * frame.X_BC;
      *view = perception::SegmentView(frame, near_camera, RegionOf(table), params.inspect);
      return StagedObjectCluster(view->segmentation, obj);
    };
    perception::SegmentedView view;
    const Pose2 first = ViewPoseAround(table, obj.position_W.head<2>(), 0.8, 1.1, robot, &rng);
    const perception::ObjectCandidate* cluster = look(first, &view);
    planning::GraspPlan plan;
    if (!cluster) {
      s.infeasible = "unsegmented";
    } else {
      planning::GraspTarget seen =
          planning::GraspTarget::Of(*cluster, view.segmentation.plane_height_m,
                                    near_camera.translation(), params.grasp.voxel_m);
      Rng completion = rng.Child("grasp_completion");
      planning::CompleteTarget(&seen, params.grasp.completion_max_residual_m, &completion);
      plan = planning::PlanGrasps(seen, grid, robot, first.position(), params.grasp);
      if (plan.candidates.empty()) s.infeasible = "no base pose: " + plan.reason;
    }
    Pose2 base;
    planning::GraspWaypoints w;
    planning::ArmObstacles obstacles;
    planning::GraspTarget target;
    for (std::size_t c = 0; c < std::min<std::size_t>(3, plan.candidates.size()); ++c) {
      base = plan.candidates[c].base;
      const Eigen::Vector2d dir(std::cos(base.yaw_rad), std::sin(base.yaw_rad));
      const Eigen::Vector2d back = base.position() - params.look_back_m * dir;
      perception::SegmentedView near;
      const perception::ObjectCandidate* seen = look({back.x(), back.y(), base.yaw_rad}, &near);
      if (!seen) {
        s.infeasible = "unsegmented from behind the grasp pose";
        continue;
      }
      target = planning::GraspTarget::Of(*seen, near.segmentation.plane_height_m,
                                         near_camera.translation(), params.grasp.voxel_m);
      Rng near_completion = rng.Child("grasp_completion_near");
      planning::CompleteTarget(&target, params.grasp.completion_max_residual_m, &near_completion);
      // The planned grasp, moved with the object and re-evaluated on this view.
      planning::GraspSite planned = plan.candidates[c].site;
      planned.tip_W += target.centroid_W - cluster->centroid_W;
      const Eigen::Vector2d to = planned.tip_W.head<2>() - base.position();
      base.yaw_rad = std::atan2(to.y(), to.x());
      planning::GraspRejections rejected;
      const auto site = planning::ReevaluateGrasp(
          planned, target.SurfacePoints(params.grasp.voxel_m), target.centroid_W,
          target.plane_height_m(),
          // An arm that turns its fingers keeps the grasp's heading; else the shoulder's sets it.
          planning::TurnsFingersFor(robot, planned)
              ? planned.azimuth_rad
              : planning::ShoulderHeading(robot, base, planned.tip_W),
          robot, params.grasp, false, &rejected);
      if (!site) {
        s.infeasible = "the grasp does not fit from here (" + rejected.Describe() + ")";
        continue;
      }
      w = planning::GraspArmWaypoints(*site, base, robot, params.grasp);
      if (!w.ok) {
        s.infeasible = "out of reach";
        continue;
      }
      const perception::TableRegion region = RegionOf(table);
      const Eigen::Vector3d camera_W = near_camera.translation();
      Rng completion = rng.Child("completion");
      obstacles = planning::ObstaclesFromView(
          near, static_cast<int>(seen - near.segmentation.objects.data()), params.scene, &region,
          &camera_W, &completion);
      planning::ArmCollisionChecker checker(robot, base, obstacles, params.scene.padding_m);
      checker.SetGripper(robot.gripper_max_m);
      if (!checker.SegmentFree(w.pregrasp, w.grasp, params.plan.resolution_rad, false)) {
        s.infeasible = "the grasp collides (" + checker.Contact(w.grasp, false) + ")";
        continue;
      }
      if (!checker.Free(w.pregrasp)) {  // padded, as the planner's goal
        s.infeasible = "the pre-grasp collides (" + checker.Contact(w.pregrasp) + ")";
        continue;
      }
      s.feasible = true;
      s.infeasible.clear();
      break;
    }
    if (s.feasible) {
      const planning::ArmCollisionChecker checker(robot, base, obstacles, params.scene.padding_m);
      const auto from = planning::ArmAsidePose(robot);
      const planning::ArmPath path = planning::PlanArmPath(checker, from, w.pregrasp, params.plan);
      s.status = planning::ArmPlanStatusName(path.status);
      s.direct = path.direct;
      s.plan_ms = path.plan_ms;
      s.path_rad = path.length_rad;
      s.waypoints = static_cast<int>(path.waypoints.size());
      s.checks = path.checks;
      s.octree_leaves = checker.octree_leaves();
      const auto ready = planning::ArmReadyPose(robot);
      for (const auto& [a, b] : {std::pair{from, ready}, std::pair{ready, w.pregrasp}}) {
        double d = 0;
        for (Eigen::Index j = 0; j < a.size(); ++j) d += (b[j] - a[j]) * (b[j] - a[j]);
        s.straight_rad += std::sqrt(d);
      }
      const Eigen::Vector3d grasp_W =
          base.ToIsometry() * robots::ArmForwardKinematics(robot, w.grasp).translation();
      const double open = robot.gripper_max_m;
      const double descent =
          std::max(params.straight_move_s,
                   planning::TimeArmPath({w.pregrasp, w.grasp}, robot, params.plan)[0]);
      const double settle = 0.3;
      if (path.ok()) {
        std::vector<ArmMotion::Move> moves = ArmMotion::PathMoves(path, open);
        moves.push_back({w.grasp, open, descent});
        const Execution e = Execute(xml, robot, base, aim, moves, grasp_W, 0, settle);
        s.planned_contacts = e.contacts;
        s.planned_error_m = e.error_m;
        s.planned_s = e.seconds;
      }
      const std::vector<ArmMotion::Move> straight = {{ready, open, params.straight_move_s},
                                                     {w.pregrasp, open, params.straight_move_s},
                                                     {w.grasp, open, params.straight_move_s}};
      const Execution e = Execute(xml, robot, base, aim, straight, grasp_W, 0, settle);
      s.straight_contacts = e.contacts;
      s.straight_error_m = e.error_m;
      s.straight_s = e.seconds;
    }
    out.samples.push_back(std::move(s));
    if (progress) progress(i + 1, params.scenes);
  }
  return out;
}

}  // namespace seekbench::eval
