#include "eval/report/world_picture.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/atomic_file.h"

namespace seekbench::eval {

using planning::EdgeKind;
using planning::NodeId;
using planning::NodeKind;

void WriteWorldModelPicture(const planning::WorldModel& wm, const scenes::Rect& footprint,
                            const std::string& title, const std::string& path) {
  const double ppm = 70.0, margin = 30.0, legend = 70.0;
  const int w = static_cast<int>(footprint.width() * ppm + 2 * margin);
  const int h = static_cast<int>(footprint.depth() * ppm + 2 * margin + legend);
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto px = [&](const Eigen::Vector3d& p) {
    return cv::Point(static_cast<int>(margin + (p.x() - footprint.x0_m) * ppm),
                     static_cast<int>(margin + (footprint.y1_m - p.y()) * ppm));
  };
  // Text that would run past the picture's right edge is moved left to fit.
  const auto text = [&](const std::string& s, cv::Point p, const cv::Scalar& c, double scale) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
    p.x = std::max(0, std::min(p.x, img.cols - size.width - 2));
    cv::putText(img, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, c, 1, cv::LINE_AA);
  };
  const cv::Scalar grey(150, 150, 150), dark(40, 40, 40), green(40, 150, 40), red(40, 40, 210),
      blue(200, 110, 30);
  // Rooms as outlines, doors as the `connects` edges between room centres.
  for (NodeId r : wm.Nodes(NodeKind::kRoom)) {
    const auto& n = wm.node(r);
    const Eigen::Vector3d half = 0.5 * n.extent_m;
    cv::rectangle(img, px(n.position_W + Eigen::Vector3d(-half.x(), half.y(), 0)),
                  px(n.position_W + Eigen::Vector3d(half.x(), -half.y(), 0)), grey, 1);
    text(n.name, px(n.position_W + Eigen::Vector3d(-half.x() + 0.1, -half.y() + 0.15, 0)), grey,
         0.4);
  }
  for (NodeId d : wm.Nodes(NodeKind::kDoor)) {
    const auto rooms = wm.Targets(EdgeKind::kConnects, d);
    for (NodeId r : rooms) {
      cv::line(img, px(wm.node(d).position_W), px(wm.node(r).position_W), grey, 1, cv::LINE_AA);
    }
    cv::circle(img, px(wm.node(d).position_W), 5, dark, cv::FILLED, cv::LINE_AA);
  }
  // Tables: filled when searched for the current query, with what was recognized on them.
  for (NodeId t : wm.Nodes(NodeKind::kContainer)) {
    const auto& n = wm.node(t);
    const cv::Point c = px(n.position_W);
    cv::circle(img, c, 12, n.searched ? grey : blue, n.searched ? cv::FILLED : 2, cv::LINE_AA);
    text(n.name + (n.searched ? " (searched)" : ""), c + cv::Point(15, -6), dark, 0.42);
    int k = 0;
    for (NodeId o : wm.Sources(EdgeKind::kOn, t)) {
      const auto& on = wm.node(o);
      char conf[16];
      std::snprintf(conf, sizeof(conf), " %.0f%%", 100 * on.confidence);
      text(on.label + conf, c + cv::Point(15, 10 + 14 * k++), green, 0.38);
    }
  }
  // The sought object and the table the policy believed it on.
  const auto robot = wm.Find("robot");
  for (NodeId o : wm.Nodes(NodeKind::kObject)) {
    for (NodeId t : wm.Targets(EdgeKind::kBelievedAt, o)) {
      if (robot)
        cv::arrowedLine(img, px(wm.node(*robot).position_W), px(wm.node(t).position_W), red, 2,
                        cv::LINE_AA, 0, 0.05);
      int base = 0;
      const std::string s = "believed: " + wm.node(o).label;
      const int tw = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, &base).width;
      text(s, px(wm.node(t).position_W) + cv::Point(-tw - 16, 4), red, 0.42);
    }
  }
  if (robot) {
    const auto& n = wm.node(*robot);
    const cv::Point c = px(n.position_W);
    cv::circle(img, c, 9, dark, 2, cv::LINE_AA);
    cv::line(img, c,
             px(n.position_W + 0.4 * Eigen::Vector3d(std::cos(n.yaw_rad), std::sin(n.yaw_rad), 0)),
             dark, 2, cv::LINE_AA);
  }
  const int y0 = static_cast<int>(footprint.depth() * ppm + 2 * margin);
  text(title, cv::Point(10, y0 + 18), dark, 0.5);
  text("rooms and doors (connects); tables, grey once searched; recognized objects (on, green);",
       cv::Point(10, y0 + 40), dark, 0.38);
  text("the policy's belief (believed_at, red); the robot where it believes it is (odometry)",
       cv::Point(10, y0 + 56), dark, 0.38);
  AtomicFile file(path);
  if (!cv::imwrite(file.temp_path(), img)) throw std::runtime_error("cannot write " + path);
  file.Commit();
}

}  // namespace seekbench::eval
