// `seekbench bench completion`.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/json.h"
#include "eval/bench/bench.h"
#include "eval/offline/completion_eval.h"
#include "eval/offline/perception_eval.h"
#include "eval/report/summary_format.h"

namespace seekbench::eval {
namespace {

struct Group {
  int n{0};
  std::vector<double> error_mm, coverage, ms;
  std::map<std::string, int> methods;
};

void Add(Group* g, const CompletionSample& s) {
  ++g->n;
  g->error_mm.push_back(1e3 * s.error_m);
  g->coverage.push_back(s.coverage);
  g->ms.push_back(s.ms);
  ++g->methods[s.method];
}

std::string MostChosen(const Group& g) {
  std::string best;
  int count = -1;
  for (const auto& [m, c] : g.methods) {
    if (c > count) best = m, count = c;
  }
  return best;
}

Json GroupJson(const Group& g) {
  Json methods = Json::object();
  for (const auto& [m, c] : g.methods) methods[m] = c;
  return {{"objects", g.n},
          {"error_mm_median", Quantile(g.error_mm, 0.5)},
          {"coverage_median", Quantile(g.coverage, 0.5)},
          {"ms_median", Quantile(g.ms, 0.5)},
          {"methods", methods}};
}

// One tile of the sheet: the object from above and from the side, in the camera's frame turned
// level (right: across the view; up: away from the camera, then height), 1 px a millimetre and a
// half: the true mesh grey, the completion blue, what the camera saw red.
cv::Mat Tile(const CompletionSample& s) {
  constexpr int kSide = 180, kTitle = 30;
  cv::Mat tile(kTitle + kSide, 2 * kSide, CV_8UC3, cv::Scalar(255, 255, 255));
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : s.truth) centre += p;
  centre /= std::max<std::size_t>(1, s.truth.size());
  Eigen::Vector3d depth = centre - s.camera_W;
  depth.z() = 0;
  depth.normalize();
  const Eigen::Vector3d across(depth.y(), -depth.x(), 0);
  const double px_per_m = kSide / 0.27;
  const auto draw = [&](const std::vector<Eigen::Vector3d>& points, const cv::Scalar& colour) {
    for (const auto& p : points) {
      const Eigen::Vector3d d = p - centre;
      const int u = static_cast<int>(kSide / 2 + px_per_m * d.dot(across));
      const int v_top = static_cast<int>(kTitle + kSide / 2 - px_per_m * d.dot(depth));
      const int v_side = static_cast<int>(kTitle + kSide / 2 - px_per_m * d.z());
      if (u >= 0 && u < kSide && v_top >= kTitle && v_top < kTitle + kSide) {
        tile.at<cv::Vec3b>(v_top, u) = cv::Vec3b(colour[0], colour[1], colour[2]);
      }
      if (u >= 0 && u < kSide && v_side >= kTitle && v_side < kTitle + kSide) {
        tile.at<cv::Vec3b>(v_side, kSide + u) = cv::Vec3b(colour[0], colour[1], colour[2]);
      }
    }
  };
  draw(s.truth, cv::Scalar(170, 170, 170));
  draw(s.completed, cv::Scalar(200, 90, 20));
  draw(s.observed, cv::Scalar(30, 30, 220));
  cv::line(tile, {kSide, kTitle}, {kSide, kTitle + kSide}, cv::Scalar(220, 220, 220));
  char title[128];
  std::snprintf(title, sizeof(title), "%s  %s  %.1f mm", s.category.c_str(), s.method.c_str(),
                1e3 * s.error_m);
  cv::putText(tile, title, {4, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  return tile;
}

void WriteSheet(const std::vector<CompletionSample>& samples, const std::string& path) {
  std::vector<cv::Mat> tiles;
  for (const auto& s : samples) {
    if (!s.truth.empty()) tiles.push_back(Tile(s));
  }
  if (tiles.empty()) return;
  constexpr int kColumns = 5;
  const int rows = (static_cast<int>(tiles.size()) + kColumns - 1) / kColumns;
  cv::Mat sheet(rows * tiles[0].rows, kColumns * tiles[0].cols, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const int r = static_cast<int>(i) / kColumns, c = static_cast<int>(i) % kColumns;
    tiles[i].copyTo(
        sheet(cv::Rect(c * tiles[0].cols, r * tiles[0].rows, tiles[0].cols, tiles[0].rows)));
    cv::rectangle(sheet,
                  cv::Rect(c * tiles[0].cols, r * tiles[0].rows, tiles[0].cols, tiles[0].rows),
                  cv::Scalar(200, 200, 200));
  }
  AtomicFile file(path);
  if (!cv::imwrite(file.temp_path(), sheet)) throw std::runtime_error("cannot write " + path);
  file.Commit();
}

}  // namespace

int BenchCompletionVerb(const BenchCompletionArgs& a) {
  CompletionEvalParams p;
  p.instances_per_category = a.instances;
  p.views_per_instance = a.views;
  p.seed = a.seed;
  p.camera_width = a.width;
  p.camera_height = a.height;
  p.keep_points = !a.sheet.empty();
  p.categories = CommaList(a.categories);
  const auto progress = Progress("completing");
  const CompletionEvaluation e = EvaluateCompletion(
      p, [&](int done, int total, const std::string&) { progress(done, total); });
  std::map<std::string, Group> by_category;
  std::map<std::string, int> round_by_category;
  Group all, round;  // round: rotational objects 10-20 cm across
  for (const auto& s : e.samples) {
    Add(&by_category[s.category], s);
    Add(&all, s);
    if (s.rotational && s.diameter_m >= 0.10 && s.diameter_m <= 0.20) {
      Add(&round, s);
      ++round_by_category[s.category];
    }
  }
  std::ostringstream text;
  char line[256];
  std::snprintf(line, sizeof(line), "%-20s %7s  %-22s %10s %9s %8s\n", "category", "objects",
                "method (most chosen)", "error (mm)", "coverage", "ms");
  text << line;
  Json categories = Json::array();
  double worst_mm = 0;
  for (const auto& [name, g] : by_category) {
    std::snprintf(line, sizeof(line), "%-20s %7d  %-22s %10.1f %9.2f %8.1f\n", name.c_str(), g.n,
                  MostChosen(g).c_str(), Quantile(g.error_mm, 0.5), Quantile(g.coverage, 0.5),
                  Quantile(g.ms, 0.5));
    text << line;
    worst_mm = std::max(worst_mm, Quantile(g.error_mm, 0.5));
    Json c = GroupJson(g);
    c["category"] = name;
    c["round_10_20cm_objects"] = round_by_category[name];
    categories.push_back(c);
  }
  std::snprintf(line, sizeof(line),
                "all: %d objects of %d views (%d unsegmented), median error %.1f mm, coverage "
                "%.2f, %.1f ms; worst category median %.1f mm\n"
                "round 10-20 cm across: %d objects, median error %.1f mm, %.1f ms\n"
                "targets: round <= 2 mm in <= 50 ms, every category <= 5 mm\n",
                all.n, e.views, e.unsegmented, Quantile(all.error_mm, 0.5),
                Quantile(all.coverage, 0.5), Quantile(all.ms, 0.5), worst_mm, round.n,
                Quantile(round.error_mm, 0.5), Quantile(round.ms, 0.5));
  text << line;
  Json j = {{"bench", "completion"},
            {"views", e.views},
            {"unsegmented", e.unsegmented},
            {"all", GroupJson(all)},
            {"round_10_20cm", GroupJson(round)},
            {"worst_category_error_mm_median", worst_mm},
            {"categories", categories}};
  if (!a.sheet.empty()) {
    WriteSheet(e.samples, a.sheet);
    text << "sheet: " << a.sheet << " (per category, from above and from the side: the true "
         << "surface grey, the completion blue, the view red)\n";
    j["sheet"] = a.sheet;
  }
  PrintFigures(text.str(), DumpJson(j), a.json, a.json_out);
  return 0;
}

}  // namespace seekbench::eval
