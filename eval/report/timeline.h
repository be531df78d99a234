#pragma once
/// An episode's timeline as text: per query its outcome, then the executive's events and the
/// judge's collisions one a line, with the localization error at each arrival; the passive
/// learning phase first, where there was one.

#include <string>

#include "eval/episode/episode.h"

namespace seekbench::eval {

/// @throws std::runtime_error if `path` cannot be written.
void WriteTimeline(const EpisodeTrace& trace, const std::string& path);

}  // namespace seekbench::eval
