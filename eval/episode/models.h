#pragma once
/// Where a models folder keeps the agent's learned models, and loading them.

#include <string>
#include <vector>

#include "perception/recognizer.h"

namespace seekbench::eval {

/// A recognizer path as users give it: a folder (existing, or ending in /) means
/// <folder>/recognizer.yml.gz.
std::string RecognizerPath(const std::string& folder_or_file);

/// The word-vector file of a models folder (folder/word_vectors.sbwv), of a recognizer file
/// (its folder's), or the .sbwv file itself.
std::string WordVectorsPath(const std::string& folder_or_file);

/// The calibration kept beside a recognizer file: <name>.calibration.yml for <name>.yml.gz
/// (models/recognizer.calibration.yml for models/).
std::string CalibrationPath(const std::string& folder_or_file);

/// Loads the recognizer at RecognizerPath(folder_or_file) with its calibration
/// (CalibrationPath) applied. @throws std::runtime_error on either file missing or malformed,
/// a recognizer trained by another code version (its provenance's "code" is not CodeVersion()),
/// or a calibration fitted for another recognizer, naming the `seekbench train` command to run.
perception::Recognizer LoadRecognizer(const std::string& folder_or_file);

/// How a recognizer names a home it was trained on (Recognizer::training_homes).
std::string TrainingHomeName(const std::string& scenario_name, long long seed);

/// @throws ConfigError naming `what` and the first seed of `scenario_name` that is one of the
/// homes `recognizer` was trained on: a fit or a figure there would flatter it.
void RefuseTrainingHomes(const perception::Recognizer& recognizer, const std::string& scenario_name,
                         const std::vector<long long>& seeds, const std::string& what);

}  // namespace seekbench::eval
