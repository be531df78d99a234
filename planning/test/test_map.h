#pragma once
// Two 5 x 4 m rooms joined by a 1 m door at (5, 2), one table in each.

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/types.h"
#include "perception/recognizer.h"
#include "planning/prior_map.h"
#include "planning/scan_matcher.h"

namespace seekbench::planning::testing {

/// A recognizer that knows "mug" and "book" from synthetic features (the executive tests
/// never capture frames; they need the labels).
inline perception::Recognizer MugRecognizer() {
  std::vector<perception::LabelledView> views;
  const int app = perception::AppearanceLength(perception::FeatureParams{});
  for (int l = 0; l < 2; ++l) {
    for (int i = 0; i < 3; ++i) {
      perception::ObjectFeatures f;
      f.vfh.assign(perception::kVfhBins, 0.001f * (i + 1) + 0.01f * l);
      f.extent_m = Eigen::Vector3d(0.08 + 0.1 * l + 0.002 * i, 0.08, 0.1);
      f.appearance.assign(app, 0.1f * l + 0.01f * i);
      views.push_back({l == 0 ? "mug" : "book", f});
    }
  }
  return perception::Recognizer::Train(views, {}, {5, 4, 1}, "planning tests");
}

inline PriorMap TwoRoomMap() {
  PriorMap m;
  m.footprint = {0, 0, 10, 4};
  m.rooms = {{"a", "office", {0, 0, 5, 4}}, {"b", "kitchen", {5, 0, 10, 4}}};
  auto wall = [&](double ax, double ay, double bx, double by) {
    m.walls.push_back({Eigen::Vector2d(ax, ay), Eigen::Vector2d(bx, by), 0.1});
  };
  wall(0, 0, 10, 0);
  wall(0, 4, 10, 4);
  wall(0, 0, 0, 4);
  wall(10, 0, 10, 4);
  wall(5, 0, 5, 1.5);
  wall(5, 2.5, 5, 4);
  m.doors.push_back({"d", 0, 1, Eigen::Vector2d(5, 2), 1.0});
  m.tables.push_back({"A", 0, Pose2{2.0, 3.2, 0.0}, 1.2, 0.6, 0.75});
  m.tables.push_back({"B", 1, Pose2{8.0, 0.8, 0.0}, 1.2, 0.6, 0.75});
  return m;
}

// What a planar laser at `laser` (its pose in W) with `beams` beams over `fov_rad`, centred
// ahead, would measure against the segments (range_max_m where nothing is hit).
inline LaserScan CastScan(const std::vector<Segment2>& segs, const Pose2& laser, int beams,
                          double fov_rad, double range_max_m) {
  LaserScan s;
  s.angle_min_rad = -0.5 * fov_rad;
  s.angle_increment_rad = fov_rad / beams;
  s.range_max_m = range_max_m;
  for (int i = 0; i < beams; ++i) {
    const double a = laser.yaw_rad + s.angle_min_rad + i * s.angle_increment_rad;
    const Eigen::Vector2d o = laser.position(), d(std::cos(a), std::sin(a));
    double best = s.range_max_m;
    for (const auto& [p, q] : segs) {
      const Eigen::Vector2d e = q - p;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d w = p - o;
      const double t = (w.x() * e.y() - w.y() * e.x()) / den;
      const double u = (w.x() * d.y() - w.y() * d.x()) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    s.ranges_m.push_back(static_cast<float>(best));
  }
  return s;
}

}  // namespace seekbench::planning::testing
