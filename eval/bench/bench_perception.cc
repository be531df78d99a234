// `seekbench bench perception`.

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
#include "eval/bench/bench.h"
#include "eval/episode/episode.h"
#include "eval/episode/load.h"
#include "eval/episode/models.h"
#include "eval/offline/perception_eval.h"
#include "perception/cloud.h"
#include "perception/plain_chain.h"

namespace seekbench::eval {

using Clock = std::chrono::steady_clock;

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
  Json j;
  j["scenario"] = scenario.name;
  j["frames"] = n;
  j["width"] = scenario.robot.camera.width;
  j["height"] = scenario.robot.camera.height;
  j["plain_pcl_ms_mean"] = a_ms;
  j["plain_pcl_ms_median"] = Quantile(plain_ms, 0.5);
  j["pipeline_ms_mean"] = b_ms;
  j["pipeline_ms_median"] = Quantile(ours_ms, 0.5);
  j["speedup"] = a_ms / b_ms;
  j["objects"] = visible;
  j["plain_pcl_recall"] = ra;
  j["pipeline_recall"] = rb;
  const std::string json = DumpJson(j);
  if (!a.json_out.empty()) WriteFileAtomically(a.json_out, json + "\n");
  if (a.json) {
    std::cout << json << std::endl;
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
