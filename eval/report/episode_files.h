#pragma once
/// An episode's files next to its rows (episodes/<EpisodeId>.*, store/episode_id.h): the one
/// function that writes them
/// (the world model, the timeline, the replay log, the PLSA's buffer curve, the pictures).

#include <string>

#include "eval/episode/episode.h"
#include "eval/replay/replay_log.h"
#include "eval/store/episode_id.h"
#include "scenarios/suite.h"

namespace seekbench::eval {

/// Writes episode `trace`'s files as `base`.* (base = <out>/episodes/<id>): <id>.world.json,
/// <id>.timeline.txt, <id>.replay (if `replay` is given), <id>.buffer.csv (where the PLSA
/// learned and the models have word vectors) and, with `pictures`, the top-down trajectory
/// <id>.png and the world model <id>.world.png.
void WriteEpisodeFiles(const EpisodeTrace& trace, const scenarios::SuiteVariant& variant,
                       const std::string& policy, long long seed, const AgentModels& models,
                       const ReplayRecorder* replay, bool pictures, const std::string& base);

}  // namespace seekbench::eval
