#pragma once
/// The home prior (scenes/data/home_prior.yaml): how generated homes are furnished and which
/// object groups each room type's tables hold. Data, so generation and belief can differ.

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace seekbench::scenes {

struct SizeRange {
  std::pair<double, double> length_m, width_m, height_m;
  bool round{false};  // a disc top (tables only): its diameter is the drawn length
};

struct RoomTypePrior {
  std::pair<int, int> table_count;  // inclusive
  std::vector<std::string> table_kinds;
  std::vector<std::string> furniture;
  std::map<std::string, double> group_weights;  // normalized to sum 1
};

struct HomePrior {
  std::map<std::string, RoomTypePrior> room_types;
  std::map<std::string, SizeRange> table_kinds;
  std::map<std::string, SizeRange> furniture_kinds;

  /// Loads and checks the file (every kind and group named must exist; weights >= 0 with a
  /// positive sum). @throws ConfigError naming file, line and key.
  static HomePrior Load(const std::string& path);
  /// The prior shipped with seekbench.
  static const std::string& DefaultPath();
  /// @throws std::invalid_argument naming the room type if it is unknown.
  const RoomTypePrior& Room(const std::string& type) const;
};

}  // namespace seekbench::scenes
