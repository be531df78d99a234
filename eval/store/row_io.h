#pragma once
/// Result rows as YAML: how an episode's worker process hands its rows to the suite runner.

#include <string>
#include <vector>

#include "eval/store/result.h"

namespace seekbench::eval {

/// Where an episode's process spent its time (wall clock), for the harness's overhead.
struct EpisodeTiming {
  double episode_s{0.0};  // running and scoring the episode (RunEpisode + Score)
  double outputs_s{0.0};  // writing its files: world model, timeline, buffer curve, pictures
};

std::string RowsToYaml(const std::vector<ResultRow>& rows, const std::string& episode_failure,
                       const EpisodeTiming& timing = {});
/// @throws std::runtime_error on malformed input.
std::vector<ResultRow> RowsFromYaml(const std::string& yaml, std::string* episode_failure,
                                    EpisodeTiming* timing = nullptr);

}  // namespace seekbench::eval
