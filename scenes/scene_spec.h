#pragma once
/// SceneSpec: the one description of a home (rooms, walls with door openings, doors, tables,
/// objects). It is ground truth: the MJCF writer and the judge read it; the agent never does
/// (it receives a PriorMap derived from it, as the scenario grants).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry2d.h"  // DistanceToRect, DistanceToSegment
#include "core/types.h"

namespace seekbench::scenes {

enum class Shape { kBox, kCylinder, kSphere };
const char* ShapeName(Shape s);

/// Axis-aligned rectangle in W (m).
struct Rect {
  double x0_m{0}, y0_m{0}, x1_m{0}, y1_m{0};
  double width() const { return x1_m - x0_m; }
  double depth() const { return y1_m - y0_m; }
  Eigen::Vector2d center() const { return {0.5 * (x0_m + x1_m), 0.5 * (y0_m + y1_m)}; }
  bool Contains(const Eigen::Vector2d& p, double margin_m = 0.0) const {
    return p.x() >= x0_m + margin_m && p.x() <= x1_m - margin_m && p.y() >= y0_m + margin_m &&
           p.y() <= y1_m - margin_m;
  }
};

struct Room {
  std::string name;
  std::string type;  // kitchen, living_room, office, ...
  Rect rect;
  Eigen::Vector3f floor_rgb{0.7f, 0.65f, 0.55f};
  Eigen::Vector3f wall_rgb{0.93f, 0.92f, 0.88f};
};

/// A wall segment from a to b (door openings are gaps between segments).
struct Wall {
  Eigen::Vector2d a, b;
  double thickness_m{0.1};
  double height_m{2.4};
};

/// An opening of width_m centred at center between two rooms (the topological room graph).
struct Door {
  std::string name;
  int room_a{-1};
  int room_b{-1};
  Eigen::Vector2d center;
  double width_m{1.0};
};

/// A table (the containers of thesis ch. 4 and 9): a box top on four legs, or a round top
/// (diameter length_m = width_m) on a pedestal.
struct Table {
  std::string name;           // "A".."E" in the thesis layout
  std::string kind{"table"};  // desk, counter, coffee_table, ... (home_prior.yaml)
  int room{-1};
  Pose2 pose;            // centre of the top, heading of its long side
  double length_m{1.2};  // along the heading
  double width_m{0.6};
  double height_m{0.75};  // floor to the top surface
  double top_thickness_m{0.03};
  bool round{false};
  Eigen::Vector3f rgb{0.55f, 0.38f, 0.22f};
};

/// Furniture that is not a container (sofas, beds, shelves, cabinets): a static box obstacle.
struct Furniture {
  std::string name;
  std::string kind;
  int room{-1};
  Pose2 pose;  // centre of the footprint on the floor, heading of the long side
  double length_m{1.0}, width_m{0.5}, height_m{0.8};
  Eigen::Vector3f rgb{0.45f, 0.42f, 0.40f};
};

/// One object instance resting on a table.
struct ObjectInstance {
  std::string name;                       // unique in the scene, e.g. "mug_0"
  std::string category;                   // catalog name, e.g. "mug"
  Shape shape{Shape::kBox};               // of the footprint (top-down maps, layout checks)
  Eigen::Vector3d size_m{0.1, 0.1, 0.1};  // bounding box: x, y, z extents
  Eigen::Vector3f rgb{0.5f, 0.5f, 0.5f};  // body colour
  Eigen::Vector3f accent_rgb{0.1f, 0.1f, 0.1f};
  std::string pattern{"plain"};  // texture pattern (scenes/texture.h)
  std::uint64_t texture_seed{0};
  double friction{0.8};
  int table{-1};
  Eigen::Vector3d position_W{0, 0, 0};  // centre of the bottom face
  double yaw_rad{0.0};
  double mass_kg{0.3};
  bool misplaced{false};  // drawn from a group its room type is unlikely to hold
};

/// Something the prior map does not show: a closed door leaf across an opening, a person
/// standing in a doorway, a box left on the floor. Static scenery the base laser sees.
struct Hazard {
  enum class Kind { kClosedDoor, kPerson, kFloorBox };
  std::string name;
  Kind kind{Kind::kFloorBox};
  Pose2 pose;  // centre of the footprint on the floor; a door leaf's heading runs along it
  double length_m{0.4}, width_m{0.4}, height_m{0.5};  // a person: a cylinder of diameter length_m
  int door{-1};  // closed doors and people: the index into SceneSpec::doors
};
const char* HazardKindName(Hazard::Kind k);

/// Someone in the home who asks for things and takes them (the delivery's person,
/// scenes/people.h): a body standing or seated on its chair, its hands held out together in
/// front at pose's heading, palms up, to be given the object.
struct Person {
  std::string name;  // "person_<k>", the MuJoCo body
  Pose2 pose;        // the body's centre on the floor, facing yaw_rad
  bool seated{false};
};

struct SceneSpec {
  std::string name;
  Rect footprint;
  std::vector<Room> rooms;
  std::vector<Wall> walls;
  std::vector<Door> doors;
  std::vector<Table> tables;
  std::vector<Furniture> furniture;
  std::vector<ObjectInstance> objects;
  std::vector<Hazard> hazards;
  std::vector<Person> people;  // placed by the episode for a delivery (scenes/people.h)
  Pose2 robot_start;
};

/// Unit vector along door d's opening (the direction a leaf closing it runs), from the rooms
/// it joins: along y for rooms side by side in x, along x otherwise.
Eigen::Vector2d DoorAxis(const SceneSpec& spec, const Door& d);

/// Index of the room containing p, or -1.
int RoomAt(const SceneSpec& spec, const Eigen::Vector2d& p);

}  // namespace seekbench::scenes
