// Procedural homes and the thesis apartment: rooms and doors, then walls, furniture, tables
// and objects from the home prior.

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "scenes/catalog.h"
#include "scenes/generate.h"
#include "scenes/home_prior.h"
#include "scenes/validate.h"

namespace seekbench::scenes {
namespace {

constexpr double kWallThickness = 0.1;
constexpr double kWallGap = 0.06;     // furniture stands this far from a wall's centre line + half
constexpr double kPassage = 0.85;     // free space kept between pieces of furniture
constexpr double kDoorKeepOut = 1.0;  // furniture keeps this far from a door's centre
constexpr double kApproach = 0.75;    // as the agent: table edge to robot centre
constexpr double kRobotRadius = 0.28;

// A failed attempt; the generator retries with another stream.
struct LayoutFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int Pick(Rng* rng, int n) { return rng->UniformInt(0, n - 1); }

template <class T>
void Shuffle(std::vector<T>* v, Rng* rng) {
  for (int i = static_cast<int>(v->size()) - 1; i > 0; --i)
    std::swap((*v)[i], (*v)[rng->UniformInt(0, i)]);
}

// The interval two rooms share on a wall line, if they are adjacent.
struct Adjacency {
  int a, b;
  bool vertical;  // the shared wall runs along y (at x = line)
  double line, lo, hi;
};

std::vector<Adjacency> Adjacencies(const std::vector<Room>& rooms, double min_overlap) {
  std::vector<Adjacency> out;
  const double eps = 1e-6;
  for (int i = 0; i < static_cast<int>(rooms.size()); ++i) {
    for (int j = i + 1; j < static_cast<int>(rooms.size()); ++j) {
      const Rect &a = rooms[i].rect, &b = rooms[j].rect;
      for (const bool vertical : {true, false}) {
        double line, lo, hi;
        if (vertical) {
          if (std::abs(a.x1_m - b.x0_m) < eps)
            line = a.x1_m;
          else if (std::abs(b.x1_m - a.x0_m) < eps)
            line = a.x0_m;
          else
            continue;
          lo = std::max(a.y0_m, b.y0_m);
          hi = std::min(a.y1_m, b.y1_m);
        } else {
          if (std::abs(a.y1_m - b.y0_m) < eps)
            line = a.y1_m;
          else if (std::abs(b.y1_m - a.y0_m) < eps)
            line = a.y0_m;
          else
            continue;
          lo = std::max(a.x0_m, b.x0_m);
          hi = std::min(a.x1_m, b.x1_m);
        }
        if (hi - lo >= min_overlap) out.push_back({i, j, vertical, line, lo, hi});
      }
    }
  }
  return out;
}

Eigen::Vector2d OnLine(const Adjacency& a, double t) {
  return a.vertical ? Eigen::Vector2d(a.line, t) : Eigen::Vector2d(t, a.line);
}

// Doors along a random spanning tree of the adjacency graph, plus extras.
void AddDoors(SceneSpec* s, double width, double extra_probability, Rng* rng) {
  std::vector<Adjacency> adj = Adjacencies(s->rooms, width + 0.4);
  Shuffle(&adj, rng);
  std::vector<int> parent(s->rooms.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int i) {
    return parent[i] == i ? i : parent[i] = find(parent[i]);
  };
  for (const auto& a : adj) {
    const bool joins = find(a.a) != find(a.b);
    if (!joins && rng->Uniform(0, 1) >= extra_probability) continue;
    if (joins) parent[find(a.a)] = find(a.b);
    const double c = rng->Uniform(a.lo + 0.2 + 0.5 * width, a.hi - 0.2 - 0.5 * width);
    s->doors.push_back(Door{"door_" + s->rooms[a.a].name + "_" + s->rooms[a.b].name, a.a, a.b,
                            OnLine(a, c), width});
  }
  for (int i = 1; i < static_cast<int>(s->rooms.size()); ++i) {
    if (find(i) != find(0)) throw LayoutFailure("rooms are not all connected by doors");
  }
}

// Walls: the footprint's outline and every shared interval between rooms, with door gaps.
void AddWalls(SceneSpec* s) {
  // Outer walls follow the rooms' edges that no other room shares (the footprint may have
  // notches, as the thesis apartment's).
  const double eps = 1e-6;
  for (int i = 0; i < static_cast<int>(s->rooms.size()); ++i) {
    const Rect& r = s->rooms[i].rect;
    // Each room edge, minus the parts shared with other rooms (walled once, below).
    const std::pair<Eigen::Vector2d, Eigen::Vector2d> edges[4] = {
        {{r.x0_m, r.y0_m}, {r.x1_m, r.y0_m}},
        {{r.x1_m, r.y0_m}, {r.x1_m, r.y1_m}},
        {{r.x0_m, r.y1_m}, {r.x1_m, r.y1_m}},
        {{r.x0_m, r.y0_m}, {r.x0_m, r.y1_m}}};
    for (const auto& edge : edges) {
      const Eigen::Vector2d& a = edge.first;  // named, not bound: clang 14 captures no binding
      const Eigen::Vector2d& b = edge.second;
      const bool vertical = std::abs(a.x() - b.x()) < eps;
      std::vector<std::pair<double, double>> covered;
      for (int j = 0; j < static_cast<int>(s->rooms.size()); ++j) {
        if (j == i) continue;
        const Rect& o = s->rooms[j].rect;
        if (vertical && (std::abs(o.x0_m - a.x()) < eps || std::abs(o.x1_m - a.x()) < eps)) {
          covered.push_back({std::max(o.y0_m, a.y()), std::min(o.y1_m, b.y())});
        } else if (!vertical &&
                   (std::abs(o.y0_m - a.y()) < eps || std::abs(o.y1_m - a.y()) < eps)) {
          covered.push_back({std::max(o.x0_m, a.x()), std::min(o.x1_m, b.x())});
        }
      }
      // The uncovered parts are outer walls.
      std::sort(covered.begin(), covered.end());
      double t = vertical ? a.y() : a.x();
      const double end = vertical ? b.y() : b.x();
      auto emit = [&](double t0, double t1) {
        if (t1 - t0 < 1e-3) return;
        const Eigen::Vector2d p0 =
            vertical ? Eigen::Vector2d(a.x(), t0) : Eigen::Vector2d(t0, a.y());
        const Eigen::Vector2d p1 =
            vertical ? Eigen::Vector2d(a.x(), t1) : Eigen::Vector2d(t1, a.y());
        s->walls.push_back(Wall{p0, p1, kWallThickness});
      };
      for (const auto& [lo, hi] : covered) {
        if (hi <= lo) continue;
        emit(t, lo);
        t = std::max(t, hi);
      }
      emit(t, end);
    }
  }
  // Shared walls, once per adjacent pair, split around its doors.
  for (const auto& a : Adjacencies(s->rooms, 1e-3)) {
    std::vector<std::pair<double, double>> gaps;
    for (const auto& d : s->doors) {
      if ((d.room_a == a.a && d.room_b == a.b) || (d.room_a == a.b && d.room_b == a.a)) {
        const double c = a.vertical ? d.center.y() : d.center.x();
        const double on = a.vertical ? d.center.x() : d.center.y();
        if (std::abs(on - a.line) < 1e-6)
          gaps.push_back({c - 0.5 * d.width_m, c + 0.5 * d.width_m});
      }
    }
    std::sort(gaps.begin(), gaps.end());
    double t = a.lo;
    for (const auto& [g0, g1] : gaps) {
      if (g0 - t > 1e-3) s->walls.push_back(Wall{OnLine(a, t), OnLine(a, g0), kWallThickness});
      t = g1;
    }
    if (a.hi - t > 1e-3) s->walls.push_back(Wall{OnLine(a, t), OnLine(a, a.hi), kWallThickness});
  }
}

double Draw(const std::pair<double, double>& r, Rng* rng) {
  return rng->Uniform(r.first, r.second);
}

// Axis-aligned footprint (yaw 0 or pi/2) of a box in W: centre and half-extents.
struct Placed {
  Eigen::Vector2d c, h;
};

double Gap(const Placed& a, const Placed& b) {
  const Eigen::Vector2d d = ((a.c - b.c).cwiseAbs() - a.h - b.h).cwiseMax(0.0);
  return d.norm();
}

// A free spot for a box of length x width in `room`, against a wall with some probability.
// For tables, one long side must leave room for the robot to stand and look.
std::optional<Pose2> PlaceBox(const SceneSpec& s, int room, double length, double width, bool table,
                              const std::vector<Placed>& taken, Rng* rng) {
  const Rect& r = s.rooms[room].rect;
  const double margin = 0.5 * kWallThickness + kWallGap;
  for (int attempt = 0; attempt < 300; ++attempt) {
    const bool along_x = rng->Uniform(0, 1) < 0.5;
    const double yaw = along_x ? 0.0 : 0.5 * M_PI;
    const Eigen::Vector2d h = along_x ? Eigen::Vector2d(0.5 * length, 0.5 * width)
                                      : Eigen::Vector2d(0.5 * width, 0.5 * length);
    const double x_lo = r.x0_m + margin + h.x(), x_hi = r.x1_m - margin - h.x();
    const double y_lo = r.y0_m + margin + h.y(), y_hi = r.y1_m - margin - h.y();
    if (x_lo > x_hi || y_lo > y_hi) return std::nullopt;
    Eigen::Vector2d c(rng->Uniform(x_lo, x_hi), rng->Uniform(y_lo, y_hi));
    if (rng->Uniform(0, 1) < 0.6) {  // against a wall, back to it
      const int side = rng->UniformInt(0, 3);
      if (side == 0) c.x() = x_lo;
      if (side == 1) c.x() = x_hi;
      if (side == 2) c.y() = y_lo;
      if (side == 3) c.y() = y_hi;
    }
    const Placed me{c, h};
    bool ok = true;
    for (const auto& t : taken) ok = ok && Gap(me, t) >= kPassage;
    for (const auto& d : s.doors) {
      if (d.room_a == room || d.room_b == room) {
        ok =
            ok && DistanceToRect(Pose2{c.x(), c.y(), yaw}, length, width, d.center) >= kDoorKeepOut;
      }
    }
    if (ok && table) {
      // A view point in front of one long side, inside the room and clear of other furniture.
      const Eigen::Vector2d n = along_x ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(1, 0);
      bool view = false;
      for (double sign : {1.0, -1.0}) {
        const Eigen::Vector2d v = c + sign * n * (0.5 * width + kApproach);
        const double keep = kRobotRadius + 0.2;
        bool free = r.Contains(v, keep + 0.5 * kWallThickness);
        for (const auto& t : taken)
          free = free && Gap(Placed{v, Eigen::Vector2d::Zero()}, t) >= keep;
        view = view || free;
      }
      ok = view;
    }
    if (ok) return Pose2{c.x(), c.y(), yaw};
  }
  return std::nullopt;
}

// Furniture and tables for every room, by type, then objects by the prior.
void Furnish(SceneSpec* s, const HomePrior& prior, const SceneParams& p, Rng* rng) {
  const std::vector<std::string>& groups = CatalogGroups();
  int table_no = 0;
  for (int i = 0; i < static_cast<int>(s->rooms.size()); ++i) {
    const RoomTypePrior& rt = prior.Room(s->rooms[i].type);
    std::vector<Placed> taken;
    for (const auto& kind : rt.furniture) {
      const SizeRange& size = prior.furniture_kinds.at(kind);
      const double l = Draw(size.length_m, rng), w = Draw(size.width_m, rng),
                   h = Draw(size.height_m, rng);
      const auto pose = PlaceBox(*s, i, l, w, false, taken, rng);
      if (!pose) continue;  // furniture is optional; a small room simply has less of it
      const Eigen::Vector2d he = pose->yaw_rad == 0.0 ? Eigen::Vector2d(0.5 * l, 0.5 * w)
                                                      : Eigen::Vector2d(0.5 * w, 0.5 * l);
      taken.push_back({pose->position(), he});
      Furniture f;
      f.name = kind + "_" + std::to_string(s->furniture.size());
      f.kind = kind;
      f.room = i;
      f.pose = *pose;
      f.length_m = l;
      f.width_m = w;
      f.height_m = h;
      f.rgb = Eigen::Vector3f(0.35f + 0.3f * static_cast<float>(rng->Uniform(0, 1)), 0.33f, 0.30f);
      s->furniture.push_back(f);
    }
    const int lo = p.min_tables_per_room >= 0 ? p.min_tables_per_room : rt.table_count.first;
    const int hi = p.max_tables_per_room >= 0 ? p.max_tables_per_room : rt.table_count.second;
    const int n = rt.table_kinds.empty() ? 0 : rng->UniformInt(lo, std::max(lo, hi));
    for (int k = 0; k < n; ++k) {
      const std::string& kind = rt.table_kinds[Pick(rng, static_cast<int>(rt.table_kinds.size()))];
      const SizeRange& size = prior.table_kinds.at(kind);
      Table t;
      t.kind = kind;
      t.room = i;
      t.length_m = Draw(size.length_m, rng);
      t.width_m = Draw(size.width_m, rng);
      t.height_m = Draw(size.height_m, rng);
      t.round = size.round;
      if (t.round) t.width_m = t.length_m;
      const auto pose = PlaceBox(*s, i, t.length_m, t.width_m, true, taken, rng);
      if (!pose) {
        if (k < lo) {
          throw LayoutFailure("no room for a " + kind + " in " + s->rooms[i].name + " (" +
                              s->rooms[i].type + ")");
        }
        break;
      }
      t.pose = *pose;
      t.name = std::string(1, static_cast<char>('A' + table_no % 26)) +
               (table_no >= 26 ? std::to_string(table_no / 26) : "");
      ++table_no;
      const Eigen::Vector2d he = t.pose.yaw_rad == 0.0
                                     ? Eigen::Vector2d(0.5 * t.length_m, 0.5 * t.width_m)
                                     : Eigen::Vector2d(0.5 * t.width_m, 0.5 * t.length_m);
      taken.push_back({t.pose.position(), he});
      s->tables.push_back(t);
    }
  }
  // Objects: each from a group drawn by the room's prior, or (misplaced) by its complement.
  for (int ti = 0; ti < static_cast<int>(s->tables.size()); ++ti) {
    const Table& t = s->tables[ti];
    const RoomTypePrior& rt = prior.Room(s->rooms[t.room].type);
    std::vector<ObjectInstance> on;
    std::vector<std::string> used;
    for (int k = 0; k < p.objects_per_table; ++k) {
      const bool misplaced = rng->Uniform(0, 1) < p.misplaced_rate;
      std::vector<double> w;
      for (const auto& g : groups) {
        const auto it = rt.group_weights.find(g);
        const double likely = it == rt.group_weights.end() ? 0.0 : it->second;
        w.push_back(misplaced ? (likely < 0.1 ? 1.0 : 0.0) : likely);
      }
      if (std::accumulate(w.begin(), w.end(), 0.0) <= 0) continue;
      double u = rng->Uniform(0, std::accumulate(w.begin(), w.end(), 0.0));
      int g = 0;
      while (g + 1 < static_cast<int>(w.size()) && u >= w[g]) u -= w[g++];
      std::vector<const CategoryModel*> options;
      for (const auto* c : CategoriesInGroup(groups[g])) {
        bool in_home = false;  // one instance per category per home keeps queries unambiguous
        for (const auto& o : on) in_home = in_home || o.category == c->name;
        if (p.unique_categories) {
          for (const auto& o : s->objects) in_home = in_home || o.category == c->name;
        }
        if (!in_home) options.push_back(c);
      }
      if (options.empty()) continue;
      ObjectInstance o = SampleInstance(*options[Pick(rng, static_cast<int>(options.size()))],
                                        p.size_jitter, p.color_jitter, rng);
      o.table = ti;
      o.misplaced = misplaced;
      o.name = o.category + "_" + std::to_string(s->objects.size() + on.size());
      if (TryPlaceOnTable(t, on, &o, rng)) on.push_back(o);
    }
    s->objects.insert(s->objects.end(), on.begin(), on.end());
  }
}

// Splits the footprint into `n` rooms of at least min_side on each side (guillotine cuts).
std::vector<Rect> Partition(const Rect& footprint, int n, double min_side, Rng* rng) {
  std::vector<Rect> rects{footprint};
  while (static_cast<int>(rects.size()) < n) {
    std::vector<int> order(rects.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return rects[a].width() * rects[a].depth() > rects[b].width() * rects[b].depth();
    });
    bool split = false;
    for (int i : order) {
      const Rect r = rects[i];
      for (const bool along_x : {r.width() >= r.depth(), r.width() < r.depth()}) {
        const double side = along_x ? r.width() : r.depth();
        if (side < 2 * min_side) continue;
        const double lo = std::max(0.35 * side, min_side),
                     hi = std::min(0.65 * side, side - min_side);
        const double cut = rng->Uniform(std::min(lo, hi), std::max(lo, hi));
        Rect a = r, b = r;
        if (along_x)
          a.x1_m = b.x0_m = r.x0_m + cut;
        else
          a.y1_m = b.y0_m = r.y0_m + cut;
        rects[i] = a;
        rects.push_back(b);
        split = true;
        break;
      }
      if (split) break;
    }
    if (!split)
      throw LayoutFailure("cannot fit " + std::to_string(n) + " rooms of at least " +
                          std::to_string(min_side) + " m");
  }
  return rects;
}

Eigen::Vector3f FloorColor(const std::string& type) {
  if (type == "kitchen" || type == "bathroom" || type == "laundry") return {0.78f, 0.80f, 0.82f};
  if (type == "patio") return {0.55f, 0.62f, 0.45f};
  if (type == "bedroom" || type == "kids_room") return {0.72f, 0.62f, 0.55f};
  return {0.70f, 0.62f, 0.50f};
}

Pose2 StartIn(const SceneSpec& s, int room, double clearance, Rng* rng) {
  SceneSpec only = s;
  only.rooms = {s.rooms[room]};
  return SampleRobotStart(only, clearance, kRobotRadius, rng);
}

// Retries `attempt` with fresh streams until the home validates.
template <class F>
SceneSpec Retry(const std::string& what, Rng* rng, F attempt) {
  std::string last;
  for (int k = 0; k < 30; ++k) {
    Rng a = rng->Child("attempt_" + std::to_string(k));
    try {
      SceneSpec s = attempt(&a);
      const auto problems = Validate(s);
      if (problems.empty()) return s;
      last = problems.front();
    } catch (const LayoutFailure& e) {
      last = e.what();
    }
  }
  throw std::runtime_error("scene generation (" + what + ", seed " + std::to_string(rng->seed()) +
                           "): no valid home in 30 attempts; last problem: " + last);
}

HomePrior LoadPrior(const SceneParams& p) {
  return HomePrior::Load(p.prior.empty() ? HomePrior::DefaultPath() : p.prior);
}

}  // namespace

const std::vector<std::string>& DefaultRoomTypes() {
  static const std::vector<std::string> kTypes = {
      "living_room", "kitchen",  "bedroom",   "office",      "bathroom", "hallway",
      "entrance",    "workshop", "kids_room", "dining_room", "patio",    "laundry"};
  return kTypes;
}

SceneSpec ProceduralHome(const SceneParams& p, Rng* rng) {
  if (p.rooms < 1 || p.rooms > 12) throw std::invalid_argument("scene.rooms must be in [1, 12]");
  const HomePrior prior = LoadPrior(p);
  std::vector<std::string> types = p.room_types;
  if (types.empty()) types.assign(DefaultRoomTypes().begin(), DefaultRoomTypes().begin() + p.rooms);
  if (static_cast<int>(types.size()) != p.rooms) {
    throw std::invalid_argument("scene.room_types lists " + std::to_string(types.size()) +
                                " types for " + std::to_string(p.rooms) + " rooms");
  }
  for (const auto& t : types) prior.Room(t);  // throws naming an unknown type
  if (p.door_width_m < 2 * kRobotRadius + 0.2) {
    throw std::invalid_argument("scene.door_width_m must be at least the robot's width + 0.2 m (" +
                                std::to_string(2 * kRobotRadius + 0.2) + ")");
  }
  return Retry("procedural", rng, [&](Rng* a) {
    SceneSpec s;
    s.name = "procedural";
    double area = 0;
    for (int i = 0; i < p.rooms; ++i) area += a->Uniform(14.0, 24.0);
    const double aspect = a->Uniform(1.0, 1.7);
    const double w = std::sqrt(area * aspect), d = area / w;
    s.footprint = Rect{0, 0, std::max(w, p.min_room_side_m), std::max(d, p.min_room_side_m)};
    std::vector<Rect> rects = Partition(s.footprint, p.rooms, p.min_room_side_m, a);
    std::stable_sort(rects.begin(), rects.end(), [](const Rect& x, const Rect& y) {
      return x.width() * x.depth() > y.width() * y.depth();
    });
    for (int i = 0; i < p.rooms; ++i) {
      s.rooms.push_back(
          Room{types[i] + "_" + std::to_string(i), types[i], rects[i], FloorColor(types[i])});
    }
    AddDoors(&s, p.door_width_m, p.extra_door_probability, a);
    AddWalls(&s);
    Furnish(&s, prior, p, a);
    if (s.tables.empty()) throw LayoutFailure("the home has no table");
    int start_room = 0;
    for (int i = 0; i < p.rooms; ++i) {
      if (s.rooms[i].type == "entrance") start_room = i;
    }
    s.robot_start = StartIn(s, start_room, p.robot_clearance_m, a);
    return s;
  });
}

SceneSpec ThesisApartment(const SceneParams& p, Rng* rng) {
  const HomePrior prior = LoadPrior(p);
  return Retry("thesis_apartment", rng, [&](Rng* a) {
    SceneSpec s;
    s.name = "thesis_apartment";
    s.footprint = Rect{0, 0, 15.0, 8.5};
    // Ch. 8 Fig. 6: 1 entrance, 2 living room, 3 patio, 4 bathroom, 5 hallway, 6 kitchen,
    // 7 bedroom; a hallway strip joins the entrance, kitchen, bathroom and living room.
    const std::pair<const char*, Rect> rooms[] = {
        {"entrance", {0.0, 0.0, 3.0, 3.5}}, {"living_room", {5.5, 0.0, 12.0, 5.0}},
        {"patio", {12.0, 0.0, 15.0, 5.0}},  {"bathroom", {5.5, 5.0, 8.5, 8.5}},
        {"hallway", {3.0, 0.0, 5.5, 8.5}},  {"kitchen", {0.0, 3.5, 3.0, 8.5}},
        {"bedroom", {8.5, 5.0, 15.0, 8.5}}};
    for (const auto& [type, rect] : rooms)
      s.rooms.push_back(Room{type, type, rect, FloorColor(type)});
    auto door = [&](int i, int j, double x, double y) {
      s.doors.push_back(
          Door{"door_" + s.rooms[i].name + "_" + s.rooms[j].name, i, j, {x, y}, p.door_width_m});
    };
    door(0, 4, 3.0, 1.75);  // entrance - hallway
    door(5, 4, 3.0, 6.0);   // kitchen - hallway
    door(4, 1, 5.5, 2.5);   // hallway - living room
    door(4, 3, 5.5, 6.75);  // hallway - bathroom
    door(1, 2, 12.0, 2.5);  // living room - patio
    door(1, 6, 10.5, 5.0);  // living room - bedroom
    AddWalls(&s);
    Furnish(&s, prior, p, a);
    s.robot_start = StartIn(s, 0, p.robot_clearance_m, a);
    return s;
  });
}

}  // namespace seekbench::scenes
