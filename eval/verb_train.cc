#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "eval/train_objects.h"
#include "eval/verbs.h"

namespace seekbench::eval {

int TrainObjectsVerb(const TrainArgs& a) {
  TrainParams p;
  p.instances_per_category = a.instances;
  p.views_per_instance = a.views;
  p.seed = a.seed;
  p.camera_width = a.width;
  p.camera_height = a.height;
  p.render_backend = a.backend;
  const bool tty = isatty(fileno(stderr));
  const perception::ObjectModelDb db =
      TrainObjectModels(p, [&](int done, int total, const std::string& label) {
        if (tty) {
          std::cerr << "\r\033[Ktraining object models: " << done << "/" << total << " (" << label
                    << ")" << (done == total ? "\n" : "") << std::flush;
        } else {
          std::cerr << "training object models: " << done << "/" << total << " " << label << "\n";
        }
      });
  const auto parent = std::filesystem::path(a.out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  db.SaveYaml(a.out);
  int views = 0;
  for (const auto& m : db.models) views += m.views;
  if (a.json) {
    std::cout << "{\"out\": \"" << a.out << "\", \"labels\": " << db.models.size()
              << ", \"views\": " << views << "}" << std::endl;
  } else {
    std::cout << "wrote " << a.out << ": " << db.models.size() << " labels from " << views
              << " segmented views\n";
  }
  return 0;
}

}  // namespace seekbench::eval
