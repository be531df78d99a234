#include "scenes/scene_spec.h"

#include <algorithm>
#include <cmath>

namespace seekbench::scenes {

const char* ShapeName(Shape s) {
  switch (s) {
    case Shape::kBox:
      return "box";
    case Shape::kCylinder:
      return "cylinder";
    case Shape::kSphere:
      return "sphere";
  }
  return "?";
}

const char* HazardKindName(Hazard::Kind k) {
  switch (k) {
    case Hazard::Kind::kClosedDoor:
      return "closed_door";
    case Hazard::Kind::kPerson:
      return "person";
    case Hazard::Kind::kFloorBox:
      return "floor_box";
  }
  return "?";
}

Eigen::Vector2d DoorAxis(const SceneSpec& spec, const Door& d) {
  if (d.room_a >= 0 && d.room_b >= 0) {
    const Rect& a = spec.rooms[d.room_a].rect;
    const Rect& b = spec.rooms[d.room_b].rect;
    if (std::abs(a.x1_m - b.x0_m) < 1e-6 || std::abs(b.x1_m - a.x0_m) < 1e-6) return {0, 1};
    return {1, 0};
  }
  // A door to the outside: along the footprint edge it is on.
  const Rect& f = spec.footprint;
  const double dx = std::min(std::abs(d.center.x() - f.x0_m), std::abs(d.center.x() - f.x1_m));
  const double dy = std::min(std::abs(d.center.y() - f.y0_m), std::abs(d.center.y() - f.y1_m));
  return dx < dy ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(1, 0);
}

int RoomAt(const SceneSpec& spec, const Eigen::Vector2d& p) {
  for (std::size_t i = 0; i < spec.rooms.size(); ++i) {
    if (spec.rooms[i].rect.Contains(p)) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace seekbench::scenes
