#include "scenes/scene_spec.h"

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

int RoomAt(const SceneSpec& spec, const Eigen::Vector2d& p) {
  for (std::size_t i = 0; i < spec.rooms.size(); ++i) {
    if (spec.rooms[i].rect.Contains(p)) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace seekbench::scenes
