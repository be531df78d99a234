#pragma once
/// Scene generation from a seed. The thesis' two-room flat is the first layout; the
/// procedural apartment generator plugs in behind the same entry point.

#include <string>

#include "core/rng.h"
#include "scenes/catalog.h"
#include "scenes/scene_spec.h"

namespace seekbench::scenes {

/// Hazards the prior map does not show (scenes/hazards.h), placed after the generator.
struct HazardParams {
  int closed_doors{0};                         // random doors closed by a leaf
  std::vector<std::string> closed_door_names;  // and these, by name
  int people_in_doorways{0};                   // a person stands in this many open doorways
  int floor_boxes{0};                          // boxes left on the floor in open space
  bool any() const {
    return closed_doors > 0 || !closed_door_names.empty() || people_in_doorways > 0 ||
           floor_boxes > 0;
  }
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("closed_doors", &closed_doors, 0, 20);
    a->Visit("closed_door_names", &closed_door_names);
    a->Visit("people_in_doorways", &people_in_doorways, 0, 20);
    a->Visit("floor_boxes", &floor_boxes, 0, 30);
  }
};

/// The generators `Generate` knows.
const std::vector<std::string>& GeneratorNames();

/// Whether `path` names a regular file (SceneParams' check of `prior`).
bool PriorFileExists(const std::string& path);

struct SceneParams {
  std::string generator{"thesis_two_rooms"};
  int objects_per_table{3};        // 1..4
  double size_jitter{0.0};         // relative, beyond the catalog's size ranges
  double color_jitter{0.05};       // per channel, in [0, 1] units
  double robot_clearance_m{0.45};  // start pose distance from walls and tables
  // generator: procedural (and the furnishing of thesis_apartment).
  int rooms{5};                         // 1..12
  std::vector<std::string> room_types;  // empty: the first `rooms` of DefaultRoomTypes()
  int min_tables_per_room{-1};          // -1: the prior's count for the room type
  int max_tables_per_room{-1};
  double misplaced_rate{0.0};  // share of objects drawn from unlikely groups
  std::string prior;           // home prior YAML; "": HomePrior::DefaultPath()
  double min_room_side_m{2.6};
  double door_width_m{1.0};
  double extra_door_probability{0.25};  // doors beyond the spanning tree
  /// One instance per category per home, so a query by category has one answer.
  bool unique_categories{true};
  HazardParams hazards;
  /// Every field with its range (core/params.h); `tables_per_room` is [min, max], [-1, -1] for
  /// the prior's count per room type.
  template <class Archive>
  void Serialize(Archive* a) {
    a->VisitOneOf("generator", &generator, GeneratorNames());
    a->Visit("objects_per_table", &objects_per_table, 1, 4);
    a->Visit("size_jitter", &size_jitter, 0.0, 0.3);
    a->Visit("color_jitter", &color_jitter, 0.0, 0.3);
    a->Visit("robot_clearance_m", &robot_clearance_m, 0.3, 2.0);
    a->Visit("rooms", &rooms, 1, 12);
    a->Visit("room_types", &room_types);
    a->Require(room_types.empty() || static_cast<int>(room_types.size()) == rooms, "room_types",
               "one type per room (scene.rooms = " + std::to_string(rooms) + ")");
    std::vector<int> tables_per_room{min_tables_per_room, max_tables_per_room};
    a->Visit("tables_per_room", &tables_per_room);
    const bool prior_count = tables_per_room == std::vector<int>{-1, -1};
    a->Require(
        tables_per_room.size() == 2 &&
            (prior_count || (tables_per_room[0] >= 0 && tables_per_room[0] <= tables_per_room[1] &&
                             tables_per_room[1] <= 6)),
        "tables_per_room", "[min, max] with 0 <= min <= max <= 6");
    if (tables_per_room.size() == 2) {
      min_tables_per_room = tables_per_room[0];
      max_tables_per_room = tables_per_room[1];
    }
    a->Visit("misplaced_rate", &misplaced_rate, 0.0, 1.0);
    a->Visit("prior", &prior);
    a->Require(prior.empty() || PriorFileExists(prior), "prior",
               "a home prior YAML file that exists");
    a->Visit("min_room_side_m", &min_room_side_m, 1.5, 10.0);
    a->Visit("door_width_m", &door_width_m, 0.76, 3.0);
    a->Visit("extra_door_probability", &extra_door_probability, 0.0, 1.0);
    a->Visit("unique_categories", &unique_categories);
    a->Section("hazards", &hazards);
  }
};

/// Room types a procedural home gets, in order, when the scenario names none.
const std::vector<std::string>& DefaultRoomTypes();

/// Builds the scene `params.generator` names. Deterministic in (params, rng seed).
/// @throws std::invalid_argument for an unknown generator; std::runtime_error (naming the seed)
/// when a valid layout cannot be produced.
SceneSpec Generate(const SceneParams& params, Rng* rng);

/// Thesis ch. 4 Fig. 8 / ch. 9: two rooms of a 65 m^2 flat joined by a door, tables A-E
/// holding tools, tech gadgets, office supplies, kitchen utensils and toys.
SceneSpec ThesisTwoRooms(const SceneParams& params, Rng* rng);

/// A procedural home: the footprint partitioned into rectangular rooms (guillotine cuts),
/// doors along a random spanning tree of the adjacency graph plus extras, furniture and
/// tables by room type and objects by the home prior. Retries (bounded) until Validate passes.
SceneSpec ProceduralHome(const SceneParams& params, Rng* rng);

/// Thesis ch. 8 Fig. 6 (ch. 1 Fig. 1.12): entrance, living room, patio, bathroom, hallway,
/// kitchen and bedroom; furnished from the home prior; the robot starts at the entrance.
SceneSpec ThesisApartment(const SceneParams& params, Rng* rng);

/// A 6 x 6 m room with one table (height drawn in 0.6-0.9 m) and one seeded instance of
/// `model` near its centre: training views and catalog pictures.
SceneSpec SingleObjectScene(const CategoryModel& model, double size_jitter, double color_jitter,
                            Rng* rng);

/// Puts `o` somewhere free on table `t` (5 cm from the objects already on it, 3 cm from the
/// edge), setting its position and yaw. False if there is no room after bounded tries.
bool TryPlaceOnTable(const Table& t, const std::vector<ObjectInstance>& on_table, ObjectInstance* o,
                     Rng* rng);

/// Places `count` instances of distinct models from `groups` on `table_index` without overlap (5 cm
/// gaps).
void PlaceObjectsOnTable(SceneSpec* spec, int table_index, const std::vector<std::string>& groups,
                         int count, const SceneParams& params, Rng* rng);

/// A collision-free start pose for the robot inside some room, clear of the people in `spec`.
Pose2 SampleRobotStart(const SceneSpec& spec, double clearance_m, double robot_radius_m, Rng* rng);

}  // namespace seekbench::scenes
