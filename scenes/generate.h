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
};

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
};

/// Room types a procedural home gets, in order, when the scenario names none.
const std::vector<std::string>& DefaultRoomTypes();

/// The generators `Generate` knows.
const std::vector<std::string>& GeneratorNames();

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

/// A collision-free start pose for the robot inside some room.
Pose2 SampleRobotStart(const SceneSpec& spec, double clearance_m, double robot_radius_m, Rng* rng);

}  // namespace seekbench::scenes
