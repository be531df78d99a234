#include "eval/episode/models.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "core/code_version.h"
#include "core/error.h"
#include "perception/calibration.h"
#include "scenes/catalog.h"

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

std::string CalibrationPath(const std::string& folder_or_file) {
  std::string s = RecognizerPath(folder_or_file);
  for (const char* ext : {".gz", ".yml", ".yaml", ".xml"}) {
    const std::string e(ext);
    if (s.size() > e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0)
      s.resize(s.size() - e.size());
  }
  return s + ".calibration.yml";
}

perception::Recognizer LoadRecognizer(const std::string& folder_or_file) {
  const std::string path = RecognizerPath(folder_or_file);
  perception::Recognizer r = perception::Recognizer::Load(path);
  const std::string calibration = CalibrationPath(folder_or_file);
  const std::string fit = "fit one with `seekbench train calibration --models " + path + "`";
  // Trained by other code, its features or parameters may not be this code's.
  const std::string tag = ", code ";
  const std::size_t at = r.provenance().rfind(tag);
  const std::string code = at == std::string::npos ? "" : r.provenance().substr(at + tag.size());
  if (std::string(CodeVersion()) != "unknown" && code != CodeVersion()) {
    throw std::runtime_error(path + " was trained by code " +
                             (code.empty() ? "of no version" : code) + ", this is code " +
                             CodeVersion() + ": retrain with `seekbench train recognizer --out " +
                             path + "`, then `seekbench train calibration --models " + path + "`");
  }
  // Each label names a model of this catalog: a recognizer of another catalog would look for
  // objects no home holds, and judge by names no row can carry.
  std::set<std::string> catalog;
  for (const scenes::CategoryModel& m : scenes::Catalog()) catalog.insert(m.name);
  for (const std::string& label : r.labels()) {
    if (!catalog.count(label)) {
      throw std::runtime_error(path + ": label '" + label +
                               "' is no model of the catalog (scenes/catalog.cc): a recognizer "
                               "of another catalog; retrain with `seekbench train recognizer "
                               "--out " +
                               path + "`");
    }
  }
  if (!std::filesystem::exists(calibration)) {
    throw std::runtime_error(
        "no calibration for " + path + " at " + calibration +
        " (a models folder from before calibration, or not fitted yet): " + fit);
  }
  const perception::CalibrationRecord c = perception::LoadCalibration(calibration);
  if (c.recognizer_provenance != r.provenance()) {
    throw std::runtime_error(calibration + " was fitted for another recognizer (\"" +
                             c.recognizer_provenance + "\", not \"" + r.provenance() +
                             "\"): " + fit);
  }
  r.set_calibration(c.calibration);
  return r;
}

std::string TrainingHomeName(const std::string& scenario_name, long long seed) {
  return scenario_name + " " + std::to_string(seed);
}

void RefuseTrainingHomes(const perception::Recognizer& recognizer, const std::string& scenario_name,
                         const std::vector<long long>& seeds, const std::string& what) {
  const auto& trained = recognizer.training_homes();
  for (long long seed : seeds) {
    if (std::find(trained.begin(), trained.end(), TrainingHomeName(scenario_name, seed)) !=
        trained.end()) {
      throw ConfigError(what + ": " + scenario_name + " seed " + std::to_string(seed) +
                        " is a home the recognizer was trained on (" + recognizer.provenance() +
                        "); use other seeds, or train the recognizer on other --home-seeds");
    }
  }
}

}  // namespace seekbench::eval
