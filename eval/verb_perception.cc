// `seekbench eval perception` and `seekbench bench perception`.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <opencv2/core/utility.hpp>
#include <sstream>

#include "eval/episode.h"
#include "eval/load.h"
#include "eval/perception_eval.h"
#include "eval/train_recognizer.h"
#include "eval/verbs.h"
#include "perception/cloud.h"
#include "perception/plain_chain.h"

namespace seekbench::eval {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<long long> SeedList(const std::string& text) {
  const scenarios::SeedRange r = scenarios::ParseSeedRange(text, "--seeds");
  std::vector<long long> seeds;
  for (long long s = r.first; s <= r.last; ++s) seeds.push_back(s);
  return seeds;
}

std::function<void(int, int)> Progress(const std::string& what) {
  const bool tty = isatty(fileno(stderr));
  const auto start = Clock::now();
  return [=](int done, int total) {
    const double el = std::chrono::duration<double>(Clock::now() - start).count();
    const int eta = done > 0 ? static_cast<int>(el * (total - done) / done) : 0;
    if (tty) {
      std::cerr << "\r\033[K" << what << ": " << done << "/" << total << ", ETA " << eta << " s"
                << (done == total ? "\n" : "") << std::flush;
    } else {
      std::cerr << what << ": " << done << "/" << total << "\n";
    }
  };
}

std::string Num(double v, int digits = 3) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string FiguresJson(const PerceptionFigures& f) {
  std::ostringstream os;
  os << "{\"views\": " << f.views << ", \"table_recall\": " << Num(f.table_recall())
     << ", \"tables_in_view\": " << f.tables_in_view
     << ", \"table_precision\": " << Num(f.table_precision())
     << ", \"detections\": " << f.detections
     << ", \"table_height_error_median_m\": " << Num(Quantile(f.table_height_error_m, 0.5), 4)
     << ", \"segmentation_recall\": " << Num(f.segmentation_recall())
     << ", \"objects_visible\": " << f.objects_visible
     << ", \"segmentation_precision\": " << Num(f.segmentation_precision())
     << ", \"mean_iou\": " << Num(f.mean_iou()) << ", \"top1\": " << Num(f.top1_accuracy())
     << ", \"top3\": " << Num(f.top3_accuracy()) << ", \"recognized\": " << f.recognized
     << ", \"position_error_median_m\": " << Num(Quantile(f.position_error_m, 0.5), 4)
     << ", \"position_error_p95_m\": " << Num(Quantile(f.position_error_m, 0.95), 4)
     << ", \"pipeline_ms_median\": " << Num(Quantile(f.pipeline_ms, 0.5), 1) << "}";
  return os.str();
}

}  // namespace

int EvalPerceptionVerb(const PerceptionArgs& a) {
  cv::setNumThreads(1);  // pipeline times as on the robot's one core
  const scenarios::Scenario scenario = LoadScenarioFile(a.scenario, a.overrides);
  const perception::Recognizer recognizer = LoadRecognizer(a.models);
  PerceptionEvalParams p;
  p.views_per_table = a.views;
  p.near_distance_m = a.near_m;
  p.inspect = scenario.agent.inspect;
  if (a.no_attention) p.inspect.use_attention = false;
  const std::vector<long long> seeds = SeedList(a.seeds);
  const auto views = RenderPerceptionViews(scenario, seeds, p, Progress("rendering views"));
  const PerceptionEvaluation e = EvaluatePerception(views, recognizer, p);
  const std::string out = a.out.empty() ? "out/perception_" + scenario.name : a.out;
  std::filesystem::create_directories(out);
  const std::string confusion = out + "/confusion.png";
  WriteConfusionPng(e.near, recognizer.labels(), confusion);
  std::ostringstream json;
  json << "{\"scenario\": \"" << scenario.name << "\", \"seeds\": \"" << a.seeds
       << "\", \"near_m\": " << a.near_m
       << ", \"attention\": " << (p.inspect.use_attention ? "true" : "false")
       << ", \"near\": " << FiguresJson(e.near) << ", \"all\": " << FiguresJson(e.all)
       << ", \"confusion_png\": \"" << confusion << "\"}";
  if (!a.json_out.empty()) std::ofstream(a.json_out) << json.str() << "\n";
  if (a.json) {
    std::cout << json.str() << std::endl;
    return 0;
  }
  auto row = [&](const std::string& name, double near, double all, const std::string& target,
                 int digits = 3) {
    std::cout << std::left << std::setw(32) << name << std::right << std::setw(10)
              << Num(near, digits) << std::setw(10) << Num(all, digits) << "   " << target << "\n";
  };
  std::cout << "perception on " << scenario.name << ", seeds " << a.seeds << ": " << e.all.views
            << " views, " << e.near.views << " within " << a.near_m << " m of the table\n";
  std::cout << std::left << std::setw(32) << "" << std::right << std::setw(10)
            << ("<= " + Num(a.near_m, 1) + " m") << std::setw(10) << "all"
            << "   target\n";
  row("table recall", e.near.table_recall(), e.all.table_recall(), ">= 0.98");
  row("table precision", e.near.table_precision(), e.all.table_precision(), "");
  row("table height error, median (cm)", 100 * Quantile(e.near.table_height_error_m, 0.5),
      100 * Quantile(e.all.table_height_error_m, 0.5), "", 2);
  row("segmentation recall (IoU >= 0.5)", e.near.segmentation_recall(), e.all.segmentation_recall(),
      ">= 0.9");
  row("segmentation precision", e.near.segmentation_precision(), e.all.segmentation_precision(),
      "");
  row("mean IoU", e.near.mean_iou(), e.all.mean_iou(), "");
  row("recognition top-1", e.near.top1_accuracy(), e.all.top1_accuracy(), ">= 0.8");
  row("recognition top-3", e.near.top3_accuracy(), e.all.top3_accuracy(), ">= 0.95");
  row("position error, median (cm)", 100 * Quantile(e.near.position_error_m, 0.5),
      100 * Quantile(e.all.position_error_m, 0.5), "<= 1.5", 2);
  row("position error, 95th pct (cm)", 100 * Quantile(e.near.position_error_m, 0.95),
      100 * Quantile(e.all.position_error_m, 0.95), "", 2);
  row("pipeline ms per view, median", Quantile(e.near.pipeline_ms, 0.5),
      Quantile(e.all.pipeline_ms, 0.5), "", 1);
  std::cout << "objects scored: " << e.near.objects_visible << " near, " << e.all.objects_visible
            << " all; confusion matrix (near views): " << confusion << "\n";
  return 0;
}

int BenchPerceptionVerb(const PerceptionArgs& a) {
  cv::setNumThreads(1);  // the targets are for one core
  const scenarios::Scenario scenario = LoadScenarioFile(a.scenario, a.overrides);
  const perception::Recognizer recognizer = LoadRecognizer(a.models);
  PerceptionEvalParams p;
  p.views_per_table = a.views;
  p.inspect = scenario.agent.inspect;
  p.max_distance_m = a.near_m;  // the speed target is for views the robot inspects from
  const auto views =
      RenderPerceptionViews(scenario, SeedList(a.seeds), p, Progress("rendering views"));
  // Recall by one criterion for both chains: a cluster centroid inside the object's box
  // (grown by 2 cm), for objects on the viewed table with enough pixels.
  auto found = [](const PerceptionView::Object& o, const Eigen::Vector3d& c) {
    const Eigen::Vector3d d = (c - o.centre_W).cwiseAbs();
    const double r = 0.5 * o.size_m.head<2>().norm() + 0.02;
    return d.head<2>().norm() <= r && d.z() <= 0.5 * o.size_m.z() + 0.02;
  };
  double plain_s = 0, ours_s = 0;
  int visible = 0, plain_found = 0, ours_found = 0;
  std::vector<double> plain_ms, ours_ms;
  for (const auto& v : views) {
    std::vector<int> pixels(v.objects.size(), 0);
    for (std::size_t i = 0; i < v.pixel_object.size(); ++i)
      if (v.pixel_object[i] >= 0 && v.frame.depth.depth_m[i] > 0) ++pixels[v.pixel_object[i]];
    auto t0 = Clock::now();
    const PointCloud full = perception::DepthToCloud(v.frame, v.X_WC, 1);
    const perception::PlainChainResult plain =
        perception::RunPlainPclChain(full, v.X_WC.translation(), recognizer);
    const double a_s = std::chrono::duration<double>(Clock::now() - t0).count();
    t0 = Clock::now();
    const perception::Inspection ours =
        perception::InspectTable(v.frame, v.X_WC, v.region, recognizer, p.inspect);
    const double b_s = std::chrono::duration<double>(Clock::now() - t0).count();
    plain_s += a_s, ours_s += b_s;
    plain_ms.push_back(1e3 * a_s), ours_ms.push_back(1e3 * b_s);
    for (std::size_t k = 0; k < v.objects.size(); ++k) {
      if (v.objects[k].table != v.table || pixels[k] < 4 * p.min_visible_points) continue;
      ++visible;
      bool fa = false, fb = false;
      for (const auto& c : plain.clusters) fa = fa || found(v.objects[k], c.centroid_W);
      for (const auto& c : ours.segmentation.objects) fb = fb || found(v.objects[k], c.centroid_W);
      plain_found += fa, ours_found += fb;
    }
  }
  const int n = static_cast<int>(views.size());
  const double a_ms = n ? 1e3 * plain_s / n : NAN, b_ms = n ? 1e3 * ours_s / n : NAN;
  const double ra = visible ? static_cast<double>(plain_found) / visible : NAN;
  const double rb = visible ? static_cast<double>(ours_found) / visible : NAN;
  std::ostringstream json;
  json << "{\"scenario\": \"" << scenario.name << "\", \"frames\": " << n
       << ", \"width\": " << scenario.robot.camera.width
       << ", \"height\": " << scenario.robot.camera.height
       << ", \"plain_pcl_ms_mean\": " << Num(a_ms, 2)
       << ", \"plain_pcl_ms_median\": " << Num(Quantile(plain_ms, 0.5), 2)
       << ", \"pipeline_ms_mean\": " << Num(b_ms, 2)
       << ", \"pipeline_ms_median\": " << Num(Quantile(ours_ms, 0.5), 2)
       << ", \"speedup\": " << Num(a_ms / b_ms, 2) << ", \"objects\": " << visible
       << ", \"plain_pcl_recall\": " << Num(ra) << ", \"pipeline_recall\": " << Num(rb) << "}";
  if (!a.json_out.empty()) std::ofstream(a.json_out) << json.str() << "\n";
  if (a.json) {
    std::cout << json.str() << std::endl;
    return 0;
  }
  std::cout << "bench perception on " << scenario.name << ": " << n << " frames "
            << scenario.robot.camera.width << "x" << scenario.robot.camera.height << " within "
            << a.near_m << " m of a table, " << visible << " objects\n"
            << "  (a) plain PCL chain, full frame:   " << Num(a_ms, 1) << " ms/frame mean, "
            << Num(Quantile(plain_ms, 0.5), 1) << " median; segmentation recall " << Num(ra) << "\n"
            << "  (b) pipeline with attention:       " << Num(b_ms, 1) << " ms/frame mean, "
            << Num(Quantile(ours_ms, 0.5), 1) << " median; segmentation recall " << Num(rb) << "\n"
            << "  ratio (a)/(b): " << Num(a_ms / b_ms, 2)
            << "x   targets: (b) <= 50 ms, ratio >= 5, recall (b) >= (a)\n";
  return 0;
}

}  // namespace seekbench::eval
