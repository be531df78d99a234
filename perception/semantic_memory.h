#pragma once
/// The PLSA's semantic processing (thesis ch. 4 sec. 3.4): per container, the labels the
/// recognizer gave to what stood on it in its last N images (the buffer, 30 in the thesis),
/// averaged into one semantic vector SV_c; a query's semantic similarity to a container is
/// SS = SV(query) . SV_c (ch. 4 eq. 5), both unit vectors. Every top-k label counts, weighted
/// by its posterior, so a confusion between semantically close labels (mug for cup) still
/// points to the right place. The direct-match baseline (ch. 4 Table 2) scores the query's
/// words against the words of the buffered best labels instead.
///
/// Which images enter (cognitive attention: most of the container in view, close enough, at
/// most one a second) is decided by whoever feeds it; this class only remembers.

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "perception/query.h"
#include "perception/word_vectors.h"

namespace seekbench::perception {

/// What one image of a container showed: per object candidate, its top-k (label, posterior).
struct LabelledImage {
  double stamp_s{0};
  std::vector<std::vector<std::pair<std::string, double>>> objects;
};

class SemanticMemory {
 public:
  /// @param words the semantic model (may be null: then only direct matching works).
  /// @throws std::invalid_argument if buffer_images < 1.
  SemanticMemory(const WordVectors* words, int containers, int buffer_images);

  void AddContainer() { buffers_.emplace_back(); }
  int containers() const { return static_cast<int>(buffers_.size()); }
  int buffer_images() const { return buffer_images_; }

  /// Adds an image of `container`, dropping the oldest beyond the buffer's size.
  void Add(int container, LabelledImage image);
  const std::deque<LabelledImage>& Images(int container) const { return buffers_.at(container); }
  void Clear();

  /// SV_c: the posterior-weighted mean of the buffered labels' unit vectors, normalized;
  /// empty when the buffer holds no label the model knows (or there is no model).
  Embedding ContainerVector(int container) const;
  /// SS of `query` to `container`; nullopt when either vector is empty.
  std::optional<double> Similarity(const Embedding& query, int container) const;
  /// DirectMatch of the query against the words of the buffer's best labels ("teddy_bear":
  /// teddy, bear); nullopt for a container never seen.
  std::optional<int> DirectMatchScore(const ParsedQuery& query, int container) const;

  /// The unit vector of a recognizer label (its words summed), cached.
  const Embedding& LabelVector(const std::string& label) const;

 private:
  const WordVectors* words_;
  int buffer_images_;
  std::vector<std::deque<LabelledImage>> buffers_;
  mutable std::map<std::string, Embedding> label_vectors_;
};

}  // namespace seekbench::perception
