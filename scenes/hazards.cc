#include "scenes/hazards.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seekbench::scenes {
namespace {

// Room to keep clear around a table for the robot to stand at and look (the agent's approach
// distance, the base's radius and a margin).
constexpr double kTableKeepout = 0.75 + 0.28 + 0.15;

}  // namespace

void AddHazards(SceneSpec* spec, const HazardParams& params, Rng* rng) {
  std::vector<int> open(spec->doors.size());
  for (std::size_t i = 0; i < open.size(); ++i) open[i] = static_cast<int>(i);
  auto close = [&](int d) {
    const Door& door = spec->doors[d];
    const Eigen::Vector2d axis = DoorAxis(*spec, door);
    Hazard h;
    h.name = "closed_" + door.name;
    h.kind = Hazard::Kind::kClosedDoor;
    h.pose = Pose2{door.center.x(), door.center.y(), std::atan2(axis.y(), axis.x())};
    h.length_m = door.width_m + 0.02;
    h.width_m = 0.04;
    h.height_m = 2.0;
    h.door = d;
    spec->hazards.push_back(h);
    open.erase(std::find(open.begin(), open.end(), d));
  };
  for (const std::string& name : params.closed_door_names) {
    int found = -1;
    for (std::size_t i = 0; i < spec->doors.size(); ++i) {
      if (spec->doors[i].name == name) found = static_cast<int>(i);
    }
    if (found < 0) {
      std::string known;
      for (const auto& d : spec->doors) known += (known.empty() ? "" : ", ") + d.name;
      throw std::invalid_argument("scene.hazards.closed_door_names: no door '" + name + "' in " +
                                  spec->name + " (doors: " + known + ")");
    }
    if (std::find(open.begin(), open.end(), found) != open.end()) close(found);
  }
  if (params.closed_doors + params.people_in_doorways > static_cast<int>(open.size())) {
    throw std::invalid_argument("scene.hazards: " + std::to_string(params.closed_doors) +
                                " closed doors and " + std::to_string(params.people_in_doorways) +
                                " people in doorways, but " + spec->name + " has " +
                                std::to_string(open.size()) + " open doors");
  }
  for (int k = 0; k < params.closed_doors; ++k) {
    close(open[rng->UniformInt(0, static_cast<int>(open.size()) - 1)]);
  }
  for (int k = 0; k < params.people_in_doorways; ++k) {
    const int d = open[rng->UniformInt(0, static_cast<int>(open.size()) - 1)];
    open.erase(std::find(open.begin(), open.end(), d));
    const Door& door = spec->doors[d];
    const Eigen::Vector2d p =
        door.center + DoorAxis(*spec, door) * rng->Uniform(-0.2, 0.2) * door.width_m;
    Hazard h;
    h.name = "person_" + door.name;
    h.kind = Hazard::Kind::kPerson;
    h.pose = Pose2{p.x(), p.y(), rng->Uniform(-M_PI, M_PI)};
    h.length_m = h.width_m = 0.4;
    h.height_m = 1.7;
    h.door = d;
    spec->hazards.push_back(h);
  }
  for (int k = 0; k < params.floor_boxes; ++k) {
    Hazard h;
    h.name = "box_" + std::to_string(k);
    h.kind = Hazard::Kind::kFloorBox;
    h.length_m = rng->Uniform(0.3, 0.5);
    h.width_m = rng->Uniform(0.3, 0.5);
    h.height_m = rng->Uniform(0.45, 0.6);
    const double half = 0.5 * std::hypot(h.length_m, h.width_m);
    bool placed = false;
    for (int attempt = 0; attempt < 2000 && !placed; ++attempt) {
      const Room& room = spec->rooms[rng->UniformInt(0, static_cast<int>(spec->rooms.size()) - 1)];
      const double m = 0.3 + half;
      if (room.rect.width() < 2 * m || room.rect.depth() < 2 * m) continue;
      const Eigen::Vector2d p(rng->Uniform(room.rect.x0_m + m, room.rect.x1_m - m),
                              rng->Uniform(room.rect.y0_m + m, room.rect.y1_m - m));
      bool free = (p - spec->robot_start.position()).norm() > 0.8 + half;
      for (const auto& t : spec->tables)
        free = free && DistanceToRect(t.pose, t.length_m, t.width_m, p) > kTableKeepout + half;
      for (const auto& f : spec->furniture)
        free = free && DistanceToRect(f.pose, f.length_m, f.width_m, p) > 0.1 + half;
      for (const auto& d : spec->doors) free = free && (p - d.center).norm() > 1.0 + half;
      for (const auto& o : spec->hazards)
        free = free && DistanceToRect(o.pose, o.length_m, o.width_m, p) > 0.6 + half;
      if (!free) continue;
      h.pose = Pose2{p.x(), p.y(), rng->Uniform(-M_PI, M_PI)};
      placed = true;
    }
    if (!placed) {
      throw std::runtime_error("scene generation (seed " + std::to_string(rng->seed()) +
                               "): no free floor for hazard box " + std::to_string(k));
    }
    spec->hazards.push_back(h);
  }
}

}  // namespace seekbench::scenes
