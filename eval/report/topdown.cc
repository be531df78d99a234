#include "eval/report/topdown.h"

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/atomic_file.h"
#include "scenes/people.h"

namespace seekbench::eval {
namespace {

const cv::Scalar kQueryColors[] = {{200, 80, 30},  {40, 150, 40},  {30, 60, 200}, {160, 40, 160},
                                   {20, 160, 200}, {120, 120, 20}, {90, 90, 90}};

}  // namespace

void WriteTopDown(const EpisodeTrace& trace, const std::string& title, const std::string& path,
                  bool label_objects) {
  const scenes::SceneSpec& s = trace.spec;
  const double ppm = 70.0, margin = 30.0, legend = 22.0 * (trace.queries.size() + 2);
  const int w = static_cast<int>(s.footprint.width() * ppm + 2 * margin);
  const int h = static_cast<int>(s.footprint.depth() * ppm + 2 * margin + legend);
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(margin + (p.x() - s.footprint.x0_m) * ppm),
                     static_cast<int>(margin + (s.footprint.y1_m - p.y()) * ppm));
  };
  auto bgr = [](const Eigen::Vector3f& c) {
    return cv::Scalar(255 * c.z(), 255 * c.y(), 255 * c.x());
  };
  for (const auto& r : s.rooms) {
    cv::rectangle(img, px({r.rect.x0_m, r.rect.y1_m}), px({r.rect.x1_m, r.rect.y0_m}),
                  bgr(r.floor_rgb * 0.3f + Eigen::Vector3f::Constant(0.7f)), cv::FILLED);
    cv::putText(img, r.name + " (" + r.type + ")", px({r.rect.x0_m + 0.15, r.rect.y0_m + 0.2}),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, {90, 90, 90}, 1, cv::LINE_AA);
  }
  for (const auto& wall : s.walls) {
    cv::line(img, px(wall.a), px(wall.b), {40, 40, 40},
             std::max(2, static_cast<int>(wall.thickness_m * ppm)));
  }
  auto rect = [&](const Pose2& pose, double l, double w) {
    const double c = std::cos(pose.yaw_rad), sn = std::sin(pose.yaw_rad);
    std::vector<cv::Point> poly;
    for (const auto& [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const double x = 0.5 * u * l, y = 0.5 * v * w;
      poly.push_back(px(pose.position() + Eigen::Vector2d(c * x - sn * y, sn * x + c * y)));
    }
    return poly;
  };
  for (const auto& f : s.furniture) {
    cv::fillConvexPoly(img, rect(f.pose, f.length_m, f.width_m), {170, 170, 170}, cv::LINE_AA);
    cv::putText(img, f.kind, px(f.pose.position() + Eigen::Vector2d(-0.3, -0.05)),
                cv::FONT_HERSHEY_SIMPLEX, 0.35, {60, 60, 60}, 1, cv::LINE_AA);
  }
  for (const auto& d : s.doors) {
    cv::circle(img, px(d.center), static_cast<int>(0.5 * d.width_m * ppm), {255, 255, 255}, 2,
               cv::LINE_AA);
  }
  for (const auto& h : s.hazards) {
    const cv::Scalar red(50, 60, 200);  // this image is BGR
    if (h.kind == scenes::Hazard::Kind::kPerson) {
      cv::circle(img, px(h.pose.position()), static_cast<int>(0.5 * h.length_m * ppm), red,
                 cv::FILLED, cv::LINE_AA);
    } else {
      cv::fillConvexPoly(img, rect(h.pose, h.length_m, std::max(h.width_m, 0.08)), red,
                         cv::LINE_AA);
    }
  }
  // Who asked each delivery, where they were then: a disc, the hands ahead, the query's number.
  for (std::size_t q = 0; q < trace.queries.size(); ++q) {
    const QueryRecord& query = trace.queries[q];
    if (query.person < 0) continue;
    const cv::Scalar c = kQueryColors[q % 7];
    const Eigen::Vector2d p = query.person_pose.position();
    const Eigen::Vector2d u(std::cos(query.person_pose.yaw_rad),
                            std::sin(query.person_pose.yaw_rad));
    cv::circle(img, px(p), static_cast<int>(scenes::PersonBody::kTorsoRadius * ppm), c, cv::FILLED,
               cv::LINE_AA);
    cv::line(img, px(p), px(p + scenes::PersonBody::kHandsForward * u), c, 3, cv::LINE_AA);
    cv::putText(img, "P" + std::to_string(q + 1), px(p + Eigen::Vector2d(0.22, 0.1)),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, c, 1, cv::LINE_AA);
  }
  for (std::size_t i = 0; i < s.tables.size(); ++i) {
    const auto& t = s.tables[i];
    if (t.round) {
      cv::circle(img, px(t.pose.position()), static_cast<int>(0.5 * t.length_m * ppm),
                 {110, 150, 190}, cv::FILLED, cv::LINE_AA);
    } else {
      cv::fillConvexPoly(img, rect(t.pose, t.length_m, t.width_m), {110, 150, 190}, cv::LINE_AA);
    }
    cv::putText(img, t.name, px(t.pose.position() + Eigen::Vector2d(-0.1, -0.1)),
                cv::FONT_HERSHEY_SIMPLEX, 0.6, {30, 30, 30}, 2, cv::LINE_AA);
    if (i < trace.approach_poses.size()) {
      const Pose2& a = trace.approach_poses[i];
      cv::circle(img, px(a.position()), 4, {150, 150, 150}, 1, cv::LINE_AA);
    }
  }
  for (const auto& o : s.objects) {
    cv::circle(img, px(o.position_W.head<2>()), 3, bgr(o.rgb), cv::FILLED, cv::LINE_AA);
    if (label_objects) {
      cv::putText(img, o.category + (o.misplaced ? " (misplaced)" : ""),
                  px(o.position_W.head<2>()) + cv::Point(5, 3), cv::FONT_HERSHEY_SIMPLEX, 0.32,
                  o.misplaced ? cv::Scalar(0, 0, 200) : cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
    }
  }
  // Trajectories, one colour per query, with the visiting order at each arrival.
  for (const auto& q : trace.queries) {
    const cv::Scalar col = kQueryColors[q.index % 7];
    std::vector<cv::Point> line;
    for (const auto& smp : trace.trajectory) {
      if (smp.query == q.index) line.push_back(px(smp.truth.position()));
    }
    if (line.size() > 1) cv::polylines(img, line, false, col, 2, cv::LINE_AA);
    if (!line.empty()) cv::circle(img, line.front(), 5, col, cv::FILLED, cv::LINE_AA);
    int order = 0;
    for (std::size_t e = q.first_event; e < q.end_event; ++e) {
      const auto& ev = trace.events[e];
      if (ev.type != planning::EventType::kArrived || ev.table < 0) continue;
      const Eigen::Vector2d p = trace.approach_poses[ev.table].position();
      cv::putText(img, std::to_string(++order), px(p) + cv::Point(6 + 10 * (q.index % 3), -6),
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, col, 1, cv::LINE_AA);
    }
    const auto& target = s.objects[q.target_index].position_W;
    cv::drawMarker(img, px(target.head<2>()), col, cv::MARKER_STAR, 14, 2, cv::LINE_AA);
  }
  int y = static_cast<int>(s.footprint.depth() * ppm + 2 * margin + 14);
  cv::putText(img, title, {10, y}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  for (const auto& q : trace.queries) {
    y += 22;
    cv::line(img, {10, y - 4}, {34, y - 4}, kQueryColors[q.index % 7], 3);
    const std::string text = "query " + std::to_string(q.index + 1) + ": " + q.category +
                             " on table " + s.tables[q.target_table].name + " -> " + q.outcome;
    cv::putText(img, text, {40, y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
  }
  AtomicFile file(path);
  if (!cv::imwrite(file.temp_path(), img)) throw std::runtime_error("cannot write " + path);
  file.Commit();
}

}  // namespace seekbench::eval
