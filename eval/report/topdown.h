#pragma once
/// A top-down picture of one episode: rooms, walls, tables, objects (targets marked), and the
/// robot's true trajectory per query with the tables in visiting order.

#include <string>

#include "eval/episode/episode.h"

namespace seekbench::eval {

/// Writes a PNG (atomically: temporary file, then rename). @throws std::runtime_error.
/// With `label_objects`, every object is labelled with its category (misplaced ones marked).
void WriteTopDown(const EpisodeTrace& trace, const std::string& title, const std::string& path,
                  bool label_objects = false);

}  // namespace seekbench::eval
