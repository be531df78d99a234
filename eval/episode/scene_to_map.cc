#include "eval/episode/scene_to_map.h"

namespace seekbench::eval {

planning::PriorMap PriorMapFromScene(const scenes::SceneSpec& spec, scenarios::PriorMapKind kind) {
  using scenarios::PriorMapKind;
  planning::PriorMap m;
  m.complete = kind == PriorMapKind::kRoomsAndTables;
  m.footprint = {spec.footprint.x0_m, spec.footprint.y0_m, spec.footprint.x1_m,
                 spec.footprint.y1_m};
  if (kind == PriorMapKind::kNone) {
    m.rooms.push_back({"home", "unknown", m.footprint});
    return m;
  }
  for (const auto& r : spec.rooms) {
    m.rooms.push_back({r.name, r.type, {r.rect.x0_m, r.rect.y0_m, r.rect.x1_m, r.rect.y1_m}});
  }
  for (const auto& w : spec.walls) m.walls.push_back({w.a, w.b, w.thickness_m});
  for (const auto& d : spec.doors)
    m.doors.push_back({d.name, d.room_a, d.room_b, d.center, d.width_m, scenes::DoorAxis(spec, d)});
  if (kind == PriorMapKind::kRooms) return m;
  for (const auto& t : spec.tables) {
    m.tables.push_back({t.name, t.room, t.pose, t.length_m, t.width_m, t.height_m});
  }
  for (const auto& f : spec.furniture) m.obstacles.push_back({f.pose, f.length_m, f.width_m});
  return m;
}

}  // namespace seekbench::eval
