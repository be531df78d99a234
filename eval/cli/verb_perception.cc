// `seekbench eval perception`.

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

#include "eval/cli/verbs.h"
#include "eval/episode/episode.h"
#include "eval/episode/load.h"
#include "eval/episode/models.h"
#include "eval/offline/perception_eval.h"
#include "perception/cloud.h"
#include "perception/plain_chain.h"

namespace seekbench::eval {
namespace {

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

}  // namespace seekbench::eval
