#include "scenes/scene_json.h"

#include <cstdio>
#include <sstream>

namespace seekbench::scenes {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}
std::string Str(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}
std::string Vec(std::initializer_list<double> v) {
  std::string out = "[";
  for (double x : v) out += (out.size() > 1 ? ", " : "") + Num(x);
  return out + "]";
}
std::string PoseJson(const Pose2& p) { return Vec({p.x_m, p.y_m, p.yaw_rad}); }

}  // namespace

std::string SceneToJson(const SceneSpec& s) {
  std::ostringstream os;
  os << "{\n  \"name\": " << Str(s.name) << ",\n  \"footprint\": "
     << Vec({s.footprint.x0_m, s.footprint.y0_m, s.footprint.x1_m, s.footprint.y1_m})
     << ",\n  \"robot_start\": " << PoseJson(s.robot_start) << ",\n  \"rooms\": [";
  for (std::size_t i = 0; i < s.rooms.size(); ++i) {
    const auto& r = s.rooms[i];
    os << (i ? "," : "") << "\n    {\"name\": " << Str(r.name) << ", \"type\": " << Str(r.type)
       << ", \"rect\": " << Vec({r.rect.x0_m, r.rect.y0_m, r.rect.x1_m, r.rect.y1_m}) << "}";
  }
  os << "\n  ],\n  \"doors\": [";
  for (std::size_t i = 0; i < s.doors.size(); ++i) {
    const auto& d = s.doors[i];
    os << (i ? "," : "") << "\n    {\"name\": " << Str(d.name) << ", \"rooms\": [" << d.room_a
       << ", " << d.room_b << "], \"center\": " << Vec({d.center.x(), d.center.y()})
       << ", \"width_m\": " << Num(d.width_m) << "}";
  }
  os << "\n  ],\n  \"walls\": [";
  for (std::size_t i = 0; i < s.walls.size(); ++i) {
    const auto& w = s.walls[i];
    os << (i ? "," : "") << "\n    {\"a\": " << Vec({w.a.x(), w.a.y()})
       << ", \"b\": " << Vec({w.b.x(), w.b.y()}) << ", \"thickness_m\": " << Num(w.thickness_m)
       << "}";
  }
  os << "\n  ],\n  \"tables\": [";
  for (std::size_t i = 0; i < s.tables.size(); ++i) {
    const auto& t = s.tables[i];
    os << (i ? "," : "") << "\n    {\"name\": " << Str(t.name) << ", \"kind\": " << Str(t.kind)
       << ", \"shape\": " << Str(t.round ? "round" : "rectangular") << ", \"room\": " << t.room
       << ", \"pose\": " << PoseJson(t.pose)
       << ", \"size_m\": " << Vec({t.length_m, t.width_m, t.height_m}) << "}";
  }
  os << "\n  ],\n  \"furniture\": [";
  for (std::size_t i = 0; i < s.furniture.size(); ++i) {
    const auto& f = s.furniture[i];
    os << (i ? "," : "") << "\n    {\"name\": " << Str(f.name) << ", \"kind\": " << Str(f.kind)
       << ", \"room\": " << f.room << ", \"pose\": " << PoseJson(f.pose)
       << ", \"size_m\": " << Vec({f.length_m, f.width_m, f.height_m}) << "}";
  }
  os << "\n  ],\n  \"hazards\": [";
  for (std::size_t i = 0; i < s.hazards.size(); ++i) {
    const auto& h = s.hazards[i];
    os << (i ? "," : "") << "\n    {\"name\": " << Str(h.name)
       << ", \"kind\": " << Str(HazardKindName(h.kind)) << ", \"door\": " << h.door
       << ", \"pose\": " << PoseJson(h.pose)
       << ", \"size_m\": " << Vec({h.length_m, h.width_m, h.height_m}) << "}";
  }
  os << "\n  ],\n  \"objects\": [";
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const auto& o = s.objects[i];
    os << (i ? "," : "") << "\n    {\"name\": " << Str(o.name)
       << ", \"category\": " << Str(o.category) << ", \"shape\": " << Str(ShapeName(o.shape))
       << ", \"table\": " << o.table << ", \"misplaced\": " << (o.misplaced ? "true" : "false")
       << ", \"position_W\": " << Vec({o.position_W.x(), o.position_W.y(), o.position_W.z()})
       << ", \"yaw_rad\": " << Num(o.yaw_rad)
       << ", \"size_m\": " << Vec({o.size_m.x(), o.size_m.y(), o.size_m.z()})
       << ", \"rgb\": " << Vec({o.rgb.x(), o.rgb.y(), o.rgb.z()})
       << ", \"accent_rgb\": " << Vec({o.accent_rgb.x(), o.accent_rgb.y(), o.accent_rgb.z()})
       << ", \"pattern\": " << Str(o.pattern)
       << ", \"texture_seed\": " << Str(std::to_string(o.texture_seed))  // > 2^53: a string
       << ", \"mass_kg\": " << Num(o.mass_kg) << ", \"friction\": " << Num(o.friction) << "}";
  }
  os << "\n  ]\n}\n";
  return os.str();
}

}  // namespace seekbench::scenes
