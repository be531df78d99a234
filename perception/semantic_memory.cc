#include "perception/semantic_memory.h"

#include <stdexcept>

#include "perception/recognizer.h"

namespace seekbench::perception {

SemanticMemory::SemanticMemory(const WordVectors* words, int containers, int buffer_images)
    : words_(words), buffer_images_(buffer_images), buffers_(containers) {
  if (buffer_images < 1) throw std::invalid_argument("SemanticMemory: buffer_images must be >= 1");
}

void SemanticMemory::Add(int container, LabelledImage image) {
  auto& b = buffers_.at(container);
  b.push_back(std::move(image));
  while (static_cast<int>(b.size()) > buffer_images_) b.pop_front();
}

void SemanticMemory::Clear() {
  for (auto& b : buffers_) b.clear();
}

const Embedding& SemanticMemory::LabelVector(const std::string& label) const {
  auto it = label_vectors_.find(label);
  if (it == label_vectors_.end()) {
    Embedding e;
    if (words_ && label != kUnknownLabel) e = words_->Phrase(label);
    it = label_vectors_.emplace(label, std::move(e)).first;
  }
  return it->second;
}

Embedding SemanticMemory::ContainerVector(int container) const {
  Embedding out;
  if (!words_) return out;
  Eigen::VectorXf sum = Eigen::VectorXf::Zero(words_->dimensions());
  double weight = 0;
  for (const auto& image : buffers_.at(container)) {
    for (const auto& object : image.objects) {
      for (const auto& [label, posterior] : object) {
        const Embedding& e = LabelVector(label);
        if (e.empty() || posterior <= 0) continue;
        sum += static_cast<float>(posterior) * e.vector;
        weight += posterior;
      }
    }
  }
  if (weight > 0 && sum.norm() > 1e-6f) out.vector = sum.normalized();
  return out;
}

std::optional<double> SemanticMemory::Similarity(const Embedding& query, int container) const {
  return perception::Similarity(query, ContainerVector(container));
}

std::optional<int> SemanticMemory::DirectMatchScore(const ParsedQuery& query, int container) const {
  const auto& b = buffers_.at(container);
  if (b.empty()) return std::nullopt;
  std::vector<std::string> words;
  for (const auto& image : b) {
    for (const auto& object : image.objects) {
      if (object.empty() || object.front().first == kUnknownLabel) continue;
      for (auto& w : SplitWords(object.front().first)) words.push_back(std::move(w));
    }
  }
  return DirectMatch(query, words);
}

}  // namespace seekbench::perception
