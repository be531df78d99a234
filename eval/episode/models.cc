#include "eval/episode/models.h"

#include <filesystem>

namespace seekbench::eval {

std::string RecognizerPath(const std::string& folder_or_file) {
  namespace fs = std::filesystem;
  const std::string& s = folder_or_file;
  const bool folder = fs::is_directory(s) || (!s.empty() && s.back() == '/');
  return folder ? (fs::path(s) / "recognizer.yml.gz").string() : s;
}

std::string WordVectorsPath(const std::string& folder_or_file) {
  const std::string& s = folder_or_file;
  if (s.size() > 5 && s.compare(s.size() - 5, 5, ".sbwv") == 0) return s;
  const bool folder = std::filesystem::is_directory(s) || (!s.empty() && s.back() == '/');
  const std::filesystem::path dir =
      folder ? std::filesystem::path(s) : std::filesystem::path(s).parent_path();
  return (dir / "word_vectors.sbwv").string();
}

perception::Recognizer LoadRecognizer(const std::string& folder_or_file) {
  return perception::Recognizer::Load(RecognizerPath(folder_or_file));
}

}  // namespace seekbench::eval
