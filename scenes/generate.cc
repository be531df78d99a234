#include "scenes/generate.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <stdexcept>

#include "scenes/catalog.h"
#include "scenes/hazards.h"
#include "scenes/people.h"

namespace seekbench::scenes {
namespace {

void AddWall(SceneSpec* s, double ax, double ay, double bx, double by) {
  s->walls.push_back(Wall{Eigen::Vector2d(ax, ay), Eigen::Vector2d(bx, by)});
}

}  // namespace

bool PriorFileExists(const std::string& path) { return std::filesystem::is_regular_file(path); }

const std::vector<std::string>& GeneratorNames() {
  static const std::vector<std::string> kNames = {"thesis_two_rooms", "thesis_apartment",
                                                  "procedural"};
  return kNames;
}

SceneSpec Generate(const SceneParams& params, Rng* rng) {
  SceneSpec s;
  if (params.generator == "thesis_two_rooms") {
    s = ThesisTwoRooms(params, rng);
  } else if (params.generator == "thesis_apartment") {
    s = ThesisApartment(params, rng);
  } else if (params.generator == "procedural") {
    s = ProceduralHome(params, rng);
  } else {
    throw std::invalid_argument("unknown scene generator '" + params.generator + "'");
  }
  if (params.hazards.any()) {
    Rng hazard_rng = rng->Child("hazards");
    AddHazards(&s, params.hazards, &hazard_rng);
  }
  return s;
}

SceneSpec SingleObjectScene(const CategoryModel& model, double size_jitter, double color_jitter,
                            Rng* rng) {
  SceneSpec spec;
  spec.name = "single_" + model.name;
  spec.footprint = Rect{0, 0, 6, 6};
  spec.rooms.push_back(Room{"room", "office", spec.footprint});
  Table t;
  t.name = "T";
  t.room = 0;
  t.pose = Pose2{3.0, 3.0, 0.0};
  t.height_m = rng->Uniform(0.6, 0.9);
  spec.tables.push_back(t);
  ObjectInstance o = SampleInstance(model, size_jitter, color_jitter, rng);
  o.name = model.name + "_0";
  o.table = 0;
  o.position_W =
      Eigen::Vector3d(3.0 + rng->Uniform(-0.3, 0.3), 3.0 + rng->Uniform(-0.1, 0.1), t.height_m);
  o.yaw_rad = rng->Uniform(-M_PI, M_PI);
  spec.objects.push_back(o);
  spec.robot_start = Pose2{3.0, 1.5, M_PI / 2};
  return spec;
}

bool TryPlaceOnTable(const Table& t, const std::vector<ObjectInstance>& on_table, ObjectInstance* o,
                     Rng* rng) {
  // Footprints as centre and half-extents in the table frame; yaws are the table's plus a
  // quarter turn and a small jitter, so the extents stay tight.
  struct Footprint {
    double u, v, eu, ev;
  };
  const double c = std::cos(t.pose.yaw_rad), s = std::sin(t.pose.yaw_rad);
  auto footprint = [&](const ObjectInstance& x, double a, double u, double v) {
    return Footprint{
        u, v, 0.5 * (std::abs(std::cos(a)) * x.size_m.x() + std::abs(std::sin(a)) * x.size_m.y()),
        0.5 * (std::abs(std::sin(a)) * x.size_m.x() + std::abs(std::cos(a)) * x.size_m.y())};
  };
  std::vector<Footprint> taken;
  for (const auto& q : on_table) {
    const Eigen::Vector2d d = q.position_W.head<2>() - t.pose.position();
    taken.push_back(footprint(q, WrapAngle(q.yaw_rad - t.pose.yaw_rad), c * d.x() + s * d.y(),
                              -s * d.x() + c * d.y()));
  }
  const double gap = 0.05, edge = 0.03, yaw_jitter = 0.15;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double a = rng->UniformInt(0, 3) * 0.5 * M_PI + rng->Uniform(-yaw_jitter, yaw_jitter);
    Footprint f = footprint(*o, a, 0, 0);
    // A round top holds objects on its inscribed square (the part it collides with).
    const double half_u = t.round ? 0.5 * t.length_m / std::sqrt(2.0) : 0.5 * t.length_m;
    const double half_v = t.round ? 0.5 * t.length_m / std::sqrt(2.0) : 0.5 * t.width_m;
    const double umax = half_u - f.eu - edge, vmax = half_v - f.ev - edge;
    if (umax < 0 || vmax < 0) continue;
    f.u = rng->Uniform(-umax, umax);
    f.v = rng->Uniform(-vmax, vmax);
    bool ok = true;
    for (const auto& q : taken) {
      ok = ok &&
           !(std::abs(f.u - q.u) < f.eu + q.eu + gap && std::abs(f.v - q.v) < f.ev + q.ev + gap);
    }
    if (ok) {
      o->position_W = Eigen::Vector3d(t.pose.x_m + c * f.u - s * f.v,
                                      t.pose.y_m + s * f.u + c * f.v, t.height_m);
      o->yaw_rad = WrapAngle(t.pose.yaw_rad + a);
      return true;
    }
  }
  return false;
}

void PlaceObjectsOnTable(SceneSpec* spec, int table_index, const std::vector<std::string>& groups,
                         int count, const SceneParams& params, Rng* rng) {
  const Table& t = spec->tables.at(table_index);
  std::vector<const CategoryModel*> models;
  for (const auto& g : groups) {
    for (const CategoryModel* c : CategoriesInGroup(g)) models.push_back(c);
  }
  // A seeded choice of `count` distinct categories from the group.
  std::vector<int> order(models.size());
  std::iota(order.begin(), order.end(), 0);
  for (int i = static_cast<int>(order.size()) - 1; i > 0; --i) {
    std::swap(order[i], order[rng->UniformInt(0, i)]);
  }
  count = std::min<int>(count, static_cast<int>(models.size()));
  std::vector<const CategoryModel*> chosen;
  for (int k = 0; k < count; ++k) chosen.push_back(models[order[k]]);
  // Largest first: elongated objects are the hard ones to fit.
  std::stable_sort(chosen.begin(), chosen.end(), [](const auto* a, const auto* b) {
    return a->nominal_size_m.x() * a->nominal_size_m.y() >
           b->nominal_size_m.x() * b->nominal_size_m.y();
  });
  std::vector<ObjectInstance> placed;
  for (const CategoryModel* model : chosen) {
    ObjectInstance o = SampleInstance(*model, params.size_jitter, params.color_jitter, rng);
    o.table = table_index;
    o.name = o.category + "_" + std::to_string(spec->objects.size() + placed.size());
    if (!TryPlaceOnTable(t, placed, &o, rng)) {
      throw std::runtime_error("scene generation (seed " + std::to_string(rng->seed()) +
                               "): no room for " + o.category + " on table " + t.name);
    }
    placed.push_back(o);
  }
  spec->objects.insert(spec->objects.end(), placed.begin(), placed.end());
}

Pose2 SampleRobotStart(const SceneSpec& spec, double clearance_m, double robot_radius_m, Rng* rng) {
  const double keep = clearance_m + robot_radius_m;
  for (int attempt = 0; attempt < 10000; ++attempt) {
    const Room& room = spec.rooms[rng->UniformInt(0, static_cast<int>(spec.rooms.size()) - 1)];
    const Eigen::Vector2d p(rng->Uniform(room.rect.x0_m + keep, room.rect.x1_m - keep),
                            rng->Uniform(room.rect.y0_m + keep, room.rect.y1_m - keep));
    bool free = true;
    for (const auto& t : spec.tables)
      free = free && DistanceToRect(t.pose, t.length_m, t.width_m, p) > keep;
    for (const auto& f : spec.furniture)
      free = free && DistanceToRect(f.pose, f.length_m, f.width_m, p) > keep;
    for (const auto& h : spec.hazards)
      free = free && DistanceToRect(h.pose, h.length_m, h.width_m, p) > keep;
    for (const auto& w : spec.walls) {
      free = free && DistanceToSegment(p, w.a, w.b) > keep + 0.5 * w.thickness_m;
    }
    for (const auto& person : spec.people) {
      free = free && (person.pose.position() - p).norm() > keep + PersonBody::kFootprintRadius;
    }
    if (free) return Pose2{p.x(), p.y(), rng->Uniform(-M_PI, M_PI)};
  }
  throw std::runtime_error("scene generation (seed " + std::to_string(rng->seed()) +
                           "): no free start pose for the robot");
}

SceneSpec ThesisTwoRooms(const SceneParams& params, Rng* rng) {
  SceneSpec s;
  s.name = "thesis_two_rooms";
  // Two rooms of 5.5 x 6.0 m (66 m^2 in all), a 1.0 m door in the shared wall at x = 5.5.
  s.footprint = Rect{0.0, 0.0, 11.0, 6.0};
  s.rooms.push_back(Room{"room_1", "office", Rect{0.0, 0.0, 5.5, 6.0}, {0.72f, 0.66f, 0.56f}});
  s.rooms.push_back(
      Room{"room_2", "living_room", Rect{5.5, 0.0, 11.0, 6.0}, {0.62f, 0.66f, 0.72f}});
  AddWall(&s, 0.0, 0.0, 11.0, 0.0);
  AddWall(&s, 0.0, 6.0, 11.0, 6.0);
  AddWall(&s, 0.0, 0.0, 0.0, 6.0);
  AddWall(&s, 11.0, 0.0, 11.0, 6.0);
  const double door_y = 3.0, door_w = params.door_width_m;
  AddWall(&s, 5.5, 0.0, 5.5, door_y - 0.5 * door_w);
  AddWall(&s, 5.5, door_y + 0.5 * door_w, 5.5, 6.0);
  s.doors.push_back(Door{"door_1_2", 0, 1, Eigen::Vector2d(5.5, door_y), door_w});
  // Tables A-E as in ch. 4 Fig. 8: A, B, C in room 1; D, E in room 2.
  auto table = [&](const char* name, int room, double x, double y, double yaw, double h) {
    Table t;
    t.name = name;
    t.room = room;
    t.pose = Pose2{x, y, yaw};
    t.height_m = h;
    s.tables.push_back(t);
  };
  table("A", 0, 1.2, 5.0, 0.0, 0.75);
  table("B", 0, 4.1, 5.0, 0.0, 0.75);
  table("C", 0, 1.0, 1.6, M_PI / 2, 0.72);
  table("D", 1, 7.6, 5.0, 0.0, 0.85);
  table("E", 1, 9.8, 1.4, M_PI / 2, 0.60);
  // The five themes of ch. 4: tools, tech gadgets, office supplies, kitchen things (the
  // thesis' cups, mugs, bottles and cereal boxes), toys.
  const std::vector<std::vector<std::string>> groups = {
      {"tools"}, {"tech"}, {"office"}, {"tableware", "food"}, {"toys"}};
  Rng objects_rng = rng->Child("objects");
  for (int i = 0; i < 5; ++i) {
    PlaceObjectsOnTable(&s, i, groups[i], params.objects_per_table, params, &objects_rng);
  }
  Rng start_rng = rng->Child("robot_start");
  s.robot_start = SampleRobotStart(s, params.robot_clearance_m, 0.3, &start_rng);
  return s;
}

}  // namespace seekbench::scenes
