#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/code_version.h"
#include "core/error.h"
#include "core/json.h"
#include "eval/cli/verbs.h"
#include "eval/episode/load.h"
#include "eval/episode/models.h"
#include "eval/offline/train_recognizer.h"

namespace seekbench::eval {

bool ProvenanceDecides(const std::string& out, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  if (!fs::exists(out)) return false;
  if (std::string(CodeVersion()) != "unknown") return true;
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || fs::last_write_time(out) <= fs::last_write_time(exe)) return false;
  for (const auto& in : inputs)
    if (fs::last_write_time(out) < fs::last_write_time(in)) return false;
  return true;
}

int TrainRecognizerVerb(const TrainArgs& a) {
  TrainParams p;
  p.instances_per_category = a.instances;
  p.views_per_instance = a.views;
  p.seed = a.seed;
  p.camera_width = a.width;
  p.camera_height = a.height;
  p.render_backend = a.backend;
  p.categories = CommaList(a.categories);
  if (!a.no_homes) {
    const std::vector<long long> seeds = SeedList(a.home_seeds, "--home-seeds");
    if (seeds.front() < 100)
      throw ConfigError("--home-seeds: homes are trained on at seeds 100 and up, not " +
                        a.home_seeds);
    p.home_views_per_table = a.home_views;
    const std::vector<std::string> camera = {"robot.camera.width=" + std::to_string(a.width),
                                             "robot.camera.height=" + std::to_string(a.height)};
    for (const std::string& path : a.homes)
      p.homes.push_back({LoadScenarioFile(path, camera), seeds});
  }
  const std::string out = RecognizerPath(a.out);
  const std::string provenance = TrainProvenance(p);
  auto report = [&](const perception::Recognizer& r, bool cached) {
    if (a.json) {
      Json j;
      j["out"] = out;
      j["labels"] = r.labels().size();
      j["views"] = r.views();
      j["cached"] = cached;
      std::cout << DumpJson(j) << std::endl;
    } else {
      std::cout << (cached ? "up to date: " : "wrote ") << out << ": " << r.labels().size()
                << " labels from " << r.views() << " segmented views\n";
    }
  };
  // Up to date: trained with the same parameters and code.
  if (!a.force && ProvenanceDecides(out)) {
    try {
      const perception::Recognizer old = perception::Recognizer::Load(out);
      if (old.provenance() == provenance) {
        report(old, true);
        return 0;
      }
    } catch (const std::exception&) {
      // Unreadable or older format: train again.
    }
  }
  // The output's folder before the hours of training, so that a bad --out fails at once.
  const auto parent = std::filesystem::path(out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  const bool tty = isatty(fileno(stderr));
  const auto start = std::chrono::steady_clock::now();
  const perception::Recognizer r =
      TrainRecognizer(p, [&](int done, int total, const std::string& label) {
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double eta = done > 0 ? el * (total - done) / done : 0;
        if (tty) {
          std::cerr << "\r\033[Ktraining recognizer: " << done << "/" << total << " (" << label
                    << "), ETA " << static_cast<int>(eta) << " s" << (done == total ? "\n" : "")
                    << std::flush;
        } else {
          std::cerr << "training recognizer: " << done << "/" << total << " " << label << "\n";
        }
      });
  r.Save(out);
  report(r, false);
  return 0;
}

}  // namespace seekbench::eval
