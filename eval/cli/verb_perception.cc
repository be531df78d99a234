// `seekbench eval perception`.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>

#include "core/atomic_file.h"
#include "core/json.h"
#include "eval/cli/verbs.h"
#include "eval/episode/episode.h"
#include "eval/episode/load.h"
#include "eval/episode/models.h"
#include "eval/offline/perception_eval.h"
#include "perception/cloud.h"
#include "perception/plain_chain.h"

namespace seekbench::eval {
namespace {

Json FiguresJson(const PerceptionFigures& f) {
  Json j;
  j["views"] = f.views;
  j["table_recall"] = f.table_recall();
  j["tables_in_view"] = f.tables_in_view;
  j["table_precision"] = f.table_precision();
  j["detections"] = f.detections;
  j["table_height_error_median_m"] = Quantile(f.table_height_error_m, 0.5);
  j["segmentation_recall"] = f.segmentation_recall();
  j["objects_visible"] = f.objects_visible;
  j["segmentation_precision"] = f.segmentation_precision();
  j["mean_iou"] = f.mean_iou();
  j["top1"] = f.top1_accuracy();
  j["top3"] = f.top3_accuracy();
  j["ece"] = f.ece();
  j["ece_uncalibrated"] = f.raw_ece();
  j["recognized"] = f.recognized;
  j["position_error_median_m"] = Quantile(f.position_error_m, 0.5);
  j["position_error_p95_m"] = Quantile(f.position_error_m, 0.95);
  j["pipeline_ms_median"] = Quantile(f.pipeline_ms, 0.5);
  return j;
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
  RefuseTrainingHomes(recognizer, scenario.name, seeds, "eval perception");
  const auto views = RenderPerceptionViews(scenario, seeds, p, Progress("rendering views"));
  const PerceptionEvaluation e = EvaluatePerception(views, recognizer, p);
  const std::string out = a.out.empty() ? "out/perception_" + scenario.name : a.out;
  std::filesystem::create_directories(out);
  const std::string confusion = out + "/confusion.png";
  WriteConfusionPng(e.near, recognizer.labels(), confusion);
  const std::string reliability = out + "/reliability.png";
  WriteReliabilityPng(e.all, scenario.name + " seeds " + a.seeds + ", all views", reliability);
  Json j;
  j["scenario"] = scenario.name;
  j["seeds"] = a.seeds;
  j["near_m"] = a.near_m;
  j["attention"] = p.inspect.use_attention;
  j["near"] = FiguresJson(e.near);
  j["all"] = FiguresJson(e.all);
  j["confusion_png"] = confusion;
  j["reliability_png"] = reliability;
  j["calibration"] = {{"geometry", recognizer.calibration().geometry},
                      {"appearance", recognizer.calibration().appearance}};
  const std::string json = DumpJson(j);
  if (!a.json_out.empty()) WriteFileAtomically(a.json_out, json + "\n");
  if (a.json) {
    std::cout << json << std::endl;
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
  row("recognition top-1", e.near.top1_accuracy(), e.all.top1_accuracy(), ">= 0.93");
  row("recognition top-3", e.near.top3_accuracy(), e.all.top3_accuracy(), ">= 0.99");
  row("calibration error (ECE)", e.near.ece(), e.all.ece(), "<= 0.05");
  row("ECE uncalibrated", e.near.raw_ece(), e.all.raw_ece(), "");
  row("position error, median (cm)", 100 * Quantile(e.near.position_error_m, 0.5),
      100 * Quantile(e.all.position_error_m, 0.5), "<= 1.5", 2);
  row("position error, 95th pct (cm)", 100 * Quantile(e.near.position_error_m, 0.95),
      100 * Quantile(e.all.position_error_m, 0.95), "", 2);
  row("pipeline ms per view, median", Quantile(e.near.pipeline_ms, 0.5),
      Quantile(e.all.pipeline_ms, 0.5), "", 1);
  std::cout << "objects scored: " << e.near.objects_visible << " near, " << e.all.objects_visible
            << " all; confusion matrix (near views): " << confusion
            << "; reliability diagram (all views): " << reliability << "\n";
  return 0;
}

}  // namespace seekbench::eval
