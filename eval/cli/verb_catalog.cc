// `seekbench catalog list|render|sheet`: the object catalog as text, close-up renders of one
// model's instances, and a contact sheet of every model.

#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/json.h"
#include "eval/cli/verbs.h"
#include "eval/offline/catalog_grasps.h"
#include "robots/shelly.h"
#include "scenarios/scenario.h"
#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "sim/renderer.h"
#include "sim/video.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace fs = std::filesystem;
namespace {

std::string Range(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int i) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.2f-%.2f", lo[i], hi[i]);
  return buf;
}

// Close-up views of one seeded instance of `model` resting on a table.
std::vector<RgbImage> RenderInstance(const scenes::CategoryModel& model, std::uint64_t seed,
                                     int views, int w, int h) {
  Rng rng = Rng(seed).Child(model.name);
  const scenes::SceneSpec spec = scenes::SingleObjectScene(model, 0.0, 0.05, &rng);
  scenes::MjcfOptions opt;
  opt.offscreen_width = w;
  opt.offscreen_height = h;
  const robots::ShellyParams robot;
  sim::World world(scenes::ToMjcf(spec, robot, opt), robot);
  world.SetBasePose(spec.robot_start);
  if (world.Settle(0.3) != sim::StepStatus::kOk) throw std::runtime_error(world.diverged_reason());
  sim::Renderer renderer(world.model(), sim::GlBackend::kOsmesa, w, h);
  const scenes::ObjectInstance& o = spec.objects[0];
  const sim::BodyPose pose = world.Body(world.BodyId("obj_0"));
  const double distance = 0.12 + 2.2 * o.size_m.maxCoeff();
  std::vector<RgbImage> out;
  for (int v = 0; v < views; ++v) {
    sim::RenderedFrame frame;
    const double azimuth = 180.0 / M_PI * o.yaw_rad - 60.0 + v * 360.0 / views;
    renderer.RenderOrbit(world.data(), pose.position_W, distance, azimuth, -30.0,
                         sim::RenderRequest{true, false, false}, &frame);
    out.push_back(frame.rgb);
  }
  return out;
}

}  // namespace

int CatalogListVerb(const CatalogArgs& a) {
  const auto& catalog = scenes::Catalog();
  if (a.json) {
    Json models = Json::array();
    for (const auto& c : catalog) {
      Json m;
      m["name"] = c.name;
      m["category"] = c.group;
      m["size_min_m"] = {c.size_min_m.x(), c.size_min_m.y(), c.size_min_m.z()};
      m["size_max_m"] = {c.size_max_m.x(), c.size_max_m.y(), c.size_max_m.z()};
      m["mass_kg"] = {c.mass_min_kg, c.mass_max_kg};
      m["friction"] = c.friction;
      m["parts"] = c.parts.size();
      m["synonyms"] = c.synonyms;
      models.push_back(std::move(m));
    }
    Json j;
    j["categories"] = scenes::CatalogGroups().size();
    j["models"] = std::move(models);
    std::cout << DumpJson(j) << "\n";
    return 0;
  }
  std::ostringstream os;
  for (const auto& c : catalog) {
    char buf[256];
    std::snprintf(buf, sizeof(buf), "%-16s %-9s %s x %s x %s m  %4.2f-%4.2f kg  ", c.name.c_str(),
                  c.group.c_str(), Range(c.size_min_m, c.size_max_m, 0).c_str(),
                  Range(c.size_min_m, c.size_max_m, 1).c_str(),
                  Range(c.size_min_m, c.size_max_m, 2).c_str(), c.mass_min_kg, c.mass_max_kg);
    os << buf;
    for (std::size_t k = 0; k < c.synonyms.size(); ++k) os << (k ? ", " : "") << c.synonyms[k];
    os << "\n";
  }
  std::cout << os.str();
  std::cerr << catalog.size() << " models in " << scenes::CatalogGroups().size() << " categories\n";
  return 0;
}

int CatalogGraspsVerb(const CatalogArgs& a) {
  std::vector<robots::ArmKind> arms;
  for (const auto& [name, kind] : scenarios::ArmKindNames()) {
    if (a.arm == "all" || a.arm == name) arms.push_back(kind);
  }
  std::vector<std::vector<ModelGrasps>> tables;
  for (robots::ArmKind arm : arms) {
    robots::ShellyParams robot;
    robot.arm = arm;
    tables.push_back(CatalogGrasps(robot, planning::GraspParams{}, a.seed));
  }
  const std::size_t n = tables.front().size();
  if (a.json) {
    Json j;
    j["seed"] = a.seed;
    for (std::size_t k = 0; k < arms.size(); ++k) {
      Json models = Json::array();
      int graspable = 0;
      for (const auto& m : tables[k]) {
        graspable += m.candidates > 0;
        models.push_back({{"model", m.model},
                          {"candidates", m.candidates},
                          {"ungraspable", m.ungraspable},
                          {"reason", m.reason},
                          {"best_width_m", m.best_width_m},
                          {"best_pitch_rad", m.best_pitch_rad}});
      }
      j["arms"][robots::ArmKindName(arms[k])] = {{"graspable", graspable},
                                                 {"models", static_cast<int>(n)},
                                                 {"per_model", std::move(models)}};
    }
    std::cout << DumpJson(j) << "\n";
    return 0;
  }
  std::ostringstream os;
  os << "base poses with a grasp in reach, per arm (one instance of each model, seed " << a.seed
     << ", alone on a table):\n";
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%-16s", "model");
  os << buf;
  for (robots::ArmKind arm : arms) {
    std::snprintf(buf, sizeof(buf), " %6s", robots::ArmKindName(arm));
    os << buf;
  }
  os << "  why none (the last arm's)\n";
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof(buf), "%-16s", tables.front()[i].model.c_str());
    os << buf;
    for (const auto& t : tables) {
      std::snprintf(buf, sizeof(buf), " %6d", t[i].candidates);
      os << buf;
    }
    const ModelGrasps& last = tables.back()[i];
    if (last.candidates == 0)
      os << "  " << (last.ungraspable ? "ungraspable: " : "") << last.reason;
    os << "\n";
  }
  for (std::size_t k = 0; k < arms.size(); ++k) {
    int graspable = 0;
    for (const auto& m : tables[k]) graspable += m.candidates > 0;
    os << robots::ArmKindName(arms[k]) << ": " << graspable << " of " << n << " models graspable\n";
  }
  std::cout << os.str();
  return 0;
}

int CatalogRenderVerb(const CatalogArgs& a) {
  const scenes::CategoryModel& model = scenes::FindCategory(a.name);  // throws if unknown
  fs::create_directories(a.out);
  for (int k = 0; k < a.instances; ++k) {
    const auto views = RenderInstance(model, static_cast<std::uint64_t>(k), a.views, 640, 480);
    for (int v = 0; v < a.views; ++v) {
      sim::WritePng(
          a.out + "/" + model.name + "_" + std::to_string(k) + "_" + std::to_string(v) + ".png",
          views[v]);
    }
  }
  std::cerr << "seekbench: wrote " << a.instances << " x " << a.views << " views of " << model.name
            << " to " << a.out << "\n";
  return 0;
}

int CatalogSheetVerb(const CatalogArgs& a) {
  const auto& catalog = scenes::Catalog();
  const int tw = 200, th = 150, cols = 10;
  const int n = static_cast<int>(catalog.size()) * a.instances;
  const int rows = (n + cols - 1) / cols;
  // The sheet is an RGB image, drawn on through an OpenCV view and written by sim::WritePng.
  RgbImage sheet;
  sheet.width = cols * tw;
  sheet.height = rows * th;
  sheet.data.assign(3 * sheet.width * sheet.height, 40);
  cv::Mat canvas(sheet.height, sheet.width, CV_8UC3, sheet.data.data());
  int i = 0;
  for (const auto& model : catalog) {
    for (int k = 0; k < a.instances; ++k, ++i) {
      RgbImage im = RenderInstance(model, static_cast<std::uint64_t>(k), 1, tw, th)[0];
      cv::Mat tile(im.height, im.width, CV_8UC3, im.data.data());
      cv::putText(tile, model.name, cv::Point(4, th - 6), cv::FONT_HERSHEY_SIMPLEX, 0.42,
                  cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
      cv::putText(tile, model.name, cv::Point(4, th - 6), cv::FONT_HERSHEY_SIMPLEX, 0.42,
                  cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
      tile.copyTo(canvas(cv::Rect((i % cols) * tw, (i / cols) * th, tw, th)));
    }
    if (!isatty(2)) std::cerr << "rendered " << model.name << "\n";
  }
  if (!a.out.empty() && fs::path(a.out).has_parent_path()) {
    fs::create_directories(fs::path(a.out).parent_path());
  }
  sim::WritePng(a.out, sheet);
  std::cerr << "seekbench: wrote " << n << " renders of " << catalog.size() << " models to "
            << a.out << "\n";
  return 0;
}

}  // namespace seekbench::eval
