// `seekbench train calibration`.

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/code_version.h"
#include "core/error.h"
#include "core/json.h"
#include "eval/cli/verbs.h"
#include "eval/episode/load.h"
#include "eval/episode/models.h"
#include "eval/offline/perception_eval.h"
#include "perception/calibration.h"

namespace seekbench::eval {
namespace {

// The calibration at `out` if it was fitted with `provenance` for the recognizer of
// `recognizer_provenance` (ProvenanceDecides says when that is enough).
std::optional<perception::CalibrationRecord> UpToDate(const std::string& out,
                                                      const std::string& recognizer,
                                                      const std::string& recognizer_provenance,
                                                      const std::string& provenance) {
  if (!ProvenanceDecides(out, {recognizer})) return std::nullopt;
  try {
    perception::CalibrationRecord old = perception::LoadCalibration(out);
    if (old.provenance == provenance && old.recognizer_provenance == recognizer_provenance)
      return old;
  } catch (const std::exception&) {
    // unreadable or older format: fit again
  }
  return std::nullopt;
}

}  // namespace

int TrainCalibrationVerb(const CalibrateArgs& a) {
  const std::string recognizer_path = RecognizerPath(a.models);
  const perception::Recognizer recognizer = perception::Recognizer::Load(recognizer_path);
  const std::string out = CalibrationPath(a.models);
  // Which homes: each scenario on its training seeds, or on --seeds (100 and up).
  std::vector<std::pair<scenarios::Scenario, std::vector<long long>>> homes;
  std::string provenance = "seekbench train calibration:";
  for (const std::string& path : a.scenarios) {
    scenarios::Scenario s = LoadScenarioFile(path, a.overrides);
    std::vector<long long> seeds = SeedList(a.seeds.empty() ? s.training_seeds.Text() : a.seeds);
    if (seeds.front() < 100) {
      throw ConfigError("--seeds: calibration is fitted on training seeds (100 and up), not " +
                        a.seeds);
    }
    RefuseTrainingHomes(recognizer, s.name, seeds, "train calibration");
    provenance += " " + s.name + " seeds " + std::to_string(seeds.front()) + ".." +
                  std::to_string(seeds.back()) + ",";
    homes.emplace_back(std::move(s), std::move(seeds));
  }
  for (const auto& o : a.overrides) provenance += " " + o + ",";
  provenance += " " + std::to_string(a.views) + " views per table, precision " +
                Num(a.precision, 4) + ", miss rate " + Num(a.miss_rate, 4) + ", code " +
                CodeVersion();

  std::vector<perception::VerificationPoint> curve;  // of a fit made now
  auto report = [&](const perception::CalibrationRecord& r, bool cached) {
    if (a.json) {
      Json j;
      j["out"] = out;
      j["cached"] = cached;
      j["geometry"] = r.calibration.geometry;
      j["appearance"] = r.calibration.appearance;
      j["samples"] = r.samples;
      j["nll_before"] = r.nll_before;
      j["nll_after"] = r.nll_after;
      j["ece_before"] = r.ece_before;
      j["ece_after"] = r.ece_after;
      j["verify_accept"] = r.calibration.verification.accept;
      j["verify_reject"] = r.calibration.verification.reject;
      j["verify_eliminate"] = r.calibration.verification.eliminate;
      j["verify_precision_target"] = r.verify_precision_target;
      j["verify_miss_rate_target"] = r.verify_miss_rate_target;
      j["verify_decisions"] = r.verify_decisions;
      j["verify_precision"] = r.verify_precision;
      j["verify_recall"] = r.verify_recall;
      Json points = Json::array();
      for (const auto& p : curve)
        points.push_back({{"accept", p.accept},
                          {"precision", p.precision},
                          {"recall", p.recall},
                          {"found", p.found}});
      if (!cached) j["verify_curve"] = points;
      std::cout << DumpJson(j) << std::endl;
      return;
    }
    std::cout << (cached ? "up to date: " : "wrote ") << out << ": geometry x"
              << Num(r.calibration.geometry, 3) << ", appearance x"
              << Num(r.calibration.appearance, 3) << " from " << r.samples
              << " recognized objects; NLL " << Num(r.nll_before, 3) << " -> "
              << Num(r.nll_after, 3) << ", ECE " << Num(r.ece_before, 3) << " -> "
              << Num(r.ece_after, 3)
              << "; verification accepts at P >= " << Num(r.calibration.verification.accept, 4)
              << ", rejects a table at P < " << Num(r.calibration.verification.reject, 4)
              << ", accepts by elimination at a share >= "
              << Num(r.calibration.verification.eliminate, 4) << " (precision "
              << Num(r.verify_precision, 3) << " for " << Num(r.verify_precision_target, 3)
              << ", recall " << Num(r.verify_recall, 3) << " over " << r.verify_decisions
              << " visit decisions)\n";
  };
  if (!a.force) {
    if (const auto old = UpToDate(out, recognizer_path, recognizer.provenance(), provenance)) {
      report(*old, true);
      return 0;
    }
  }

  std::vector<perception::CalibrationSample> samples;
  std::vector<ClusterView> near_views;
  int total = 0, done = 0;
  for (const auto& [s, seeds] : homes) total += static_cast<int>(seeds.size());
  const auto progress = Progress("calibration views");
  for (const auto& [scenario, seeds] : homes) {
    PerceptionEvalParams p;
    p.views_per_table = a.views;
    p.inspect = scenario.agent.inspect;
    // One home at a time: a seed's frames are dropped once its recognitions are kept.
    for (long long seed : seeds) {
      const auto views = RenderPerceptionViews(scenario, {seed}, p);
      const PerceptionEvaluation e = EvaluatePerception(views, recognizer, p);
      samples.insert(samples.end(), e.all.samples.begin(), e.all.samples.end());
      near_views.insert(near_views.end(), e.near_views.begin(), e.near_views.end());
      progress(++done, total);
    }
  }
  if (samples.empty())
    throw std::runtime_error("train calibration: no recognized object of a known label in " +
                             std::to_string(total) + " homes");
  const perception::CalibrationFit fit = perception::FitCalibration(samples);
  perception::CalibrationRecord r;
  r.calibration = fit.calibration;
  r.recognizer_provenance = recognizer.provenance();
  r.provenance = provenance;
  r.samples = fit.samples;
  r.nll_before = fit.nll_before;
  r.nll_after = fit.nll_after;
  r.ece_before = perception::ExpectedCalibrationError(perception::TopOne(samples, {}));
  r.ece_after = perception::ExpectedCalibrationError(perception::TopOne(samples, fit.calibration));
  const perception::VerificationFit v =
      perception::FitVerification(VisitSamples(near_views, fit.calibration), a.precision,
                                  a.miss_rate, perception::VerificationThresholds{}.associate_m);
  r.calibration.verification = v.thresholds;
  curve = v.curve;
  r.verify_precision_target = a.precision;
  r.verify_miss_rate_target = a.miss_rate;
  r.verify_decisions = v.decisions;
  r.verify_precision = v.precision();
  r.verify_recall = v.recall();
  perception::SaveCalibration(r, out);
  report(r, false);
  return 0;
}

}  // namespace seekbench::eval
