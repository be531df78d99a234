#pragma once
/// Where an episode's files are found in a results folder.

#include <string>

namespace seekbench::eval {

/// The folder-relative id of an episode: "<variant>/<policy>_seed<N>"; its files are
/// <out>/episodes/<id>.*.
inline std::string EpisodeId(const std::string& variant, const std::string& policy,
                             long long seed) {
  return variant + "/" + policy + "_seed" + std::to_string(seed);
}

}  // namespace seekbench::eval
