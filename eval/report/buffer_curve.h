#pragma once
/// The PLSA's buffer-size curve (thesis ch. 4 Fig. 9): for each table, the semantic
/// similarity between the labels of objects and the table's semantic vector built from its
/// first n pictures, n = 1, 2, ..., for objects on the table (present) and on other tables
/// (absent). Computed by the evaluator, which knows what stands where, from the pictures the
/// robot learned from; plotted with gnuplot.

#include <string>
#include <vector>

#include "eval/episode/episode.h"
#include "perception/word_vectors.h"

namespace seekbench::eval {

struct BufferPoint {
  int table{0};
  int images{0};
  double present{0}, absent{0};  // mean SS over the categories on / not on the table
};

/// Points for n = 1 .. min(pictures of the table, max_images), per scene table with pictures.
std::vector<BufferPoint> BufferCurve(const EpisodeTrace& trace,
                                     const perception::WordVectors& words, int max_images = 43);

/// CSV: table,images,present,absent (table by name).
void WriteBufferCsv(const std::vector<BufferPoint>& points, const scenes::SceneSpec& spec,
                    const std::string& path);

/// The mean curve of one table over CSVs (files lacking the table are skipped): per n, the
/// mean present and absent SS and how many episodes reached n pictures.
struct MeanBufferPoint {
  int images{0};
  double present{0}, absent{0};
  int episodes{0};
};
std::vector<MeanBufferPoint> MeanBufferCurve(const std::vector<std::string>& csv_paths,
                                             const std::string& table);

/// Writes `png` with gnuplot (present and absent SS vs pictures in the buffer); false, with
/// why, if gnuplot is missing or fails.
bool PlotBufferCurve(const std::vector<MeanBufferPoint>& curve, const std::string& title,
                     const std::string& png, std::string* why);

}  // namespace seekbench::eval
