#include "scenes/scene_json.h"

#include <charconv>
#include <nlohmann/json.hpp>

#include "core/json.h"

namespace seekbench::scenes {
namespace {

Json PoseJson(const Pose2& p) { return {p.x_m, p.y_m, p.yaw_rad}; }

Json SizeJson(double length_m, double width_m, double height_m) {
  return {length_m, width_m, height_m};
}

Json Vec3Json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// The double written like `f` shortest (0.1f as 0.1, not 0.10000000149011612).
double FloatValue(float f) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof(buf), f).ptr;
  double d = f;
  std::from_chars(buf, end, d);
  return d;
}

Json RgbJson(const Eigen::Vector3f& c) {
  return {FloatValue(c.x()), FloatValue(c.y()), FloatValue(c.z())};
}

}  // namespace

std::string SceneToJson(const SceneSpec& s) {
  Json j;
  j["name"] = s.name;
  j["footprint"] = {s.footprint.x0_m, s.footprint.y0_m, s.footprint.x1_m, s.footprint.y1_m};
  j["robot_start"] = PoseJson(s.robot_start);
  Json& rooms = j["rooms"] = Json::array();
  for (const auto& r : s.rooms) {
    Json room;
    room["name"] = r.name;
    room["type"] = r.type;
    room["rect"] = {r.rect.x0_m, r.rect.y0_m, r.rect.x1_m, r.rect.y1_m};
    rooms.push_back(std::move(room));
  }
  Json& doors = j["doors"] = Json::array();
  for (const auto& d : s.doors) {
    Json door;
    door["name"] = d.name;
    door["rooms"] = {d.room_a, d.room_b};
    door["center"] = {d.center.x(), d.center.y()};
    door["width_m"] = d.width_m;
    doors.push_back(std::move(door));
  }
  Json& walls = j["walls"] = Json::array();
  for (const auto& w : s.walls) {
    Json wall;
    wall["a"] = {w.a.x(), w.a.y()};
    wall["b"] = {w.b.x(), w.b.y()};
    wall["thickness_m"] = w.thickness_m;
    walls.push_back(std::move(wall));
  }
  Json& tables = j["tables"] = Json::array();
  for (const auto& t : s.tables) {
    Json table;
    table["name"] = t.name;
    table["kind"] = t.kind;
    table["shape"] = t.round ? "round" : "rectangular";
    table["room"] = t.room;
    table["pose"] = PoseJson(t.pose);
    table["size_m"] = SizeJson(t.length_m, t.width_m, t.height_m);
    tables.push_back(std::move(table));
  }
  Json& furniture = j["furniture"] = Json::array();
  for (const auto& f : s.furniture) {
    Json piece;
    piece["name"] = f.name;
    piece["kind"] = f.kind;
    piece["room"] = f.room;
    piece["pose"] = PoseJson(f.pose);
    piece["size_m"] = SizeJson(f.length_m, f.width_m, f.height_m);
    furniture.push_back(std::move(piece));
  }
  Json& hazards = j["hazards"] = Json::array();
  for (const auto& h : s.hazards) {
    Json hazard;
    hazard["name"] = h.name;
    hazard["kind"] = HazardKindName(h.kind);
    hazard["door"] = h.door;
    hazard["pose"] = PoseJson(h.pose);
    hazard["size_m"] = SizeJson(h.length_m, h.width_m, h.height_m);
    hazards.push_back(std::move(hazard));
  }
  Json& people = j["people"] = Json::array();
  for (const auto& p : s.people) {
    Json person;
    person["name"] = p.name;
    person["pose"] = PoseJson(p.pose);
    person["seated"] = p.seated;
    people.push_back(std::move(person));
  }
  Json& objects = j["objects"] = Json::array();
  for (const auto& o : s.objects) {
    Json object;
    object["name"] = o.name;
    object["category"] = o.category;
    object["shape"] = ShapeName(o.shape);
    object["table"] = o.table;
    object["misplaced"] = o.misplaced;
    object["position_W"] = Vec3Json(o.position_W);
    object["yaw_rad"] = o.yaw_rad;
    object["size_m"] = Vec3Json(o.size_m);
    object["rgb"] = RgbJson(o.rgb);
    object["accent_rgb"] = RgbJson(o.accent_rgb);
    object["pattern"] = o.pattern;
    object["texture_seed"] = std::to_string(o.texture_seed);  // > 2^53: a string
    object["mass_kg"] = o.mass_kg;
    object["friction"] = o.friction;
    objects.push_back(std::move(object));
  }
  // Indented for people reading the preview's scene.json.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace seekbench::scenes
