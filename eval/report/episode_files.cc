#include "eval/report/episode_files.h"

#include <fstream>

#include "core/atomic_file.h"
#include "eval/report/buffer_curve.h"
#include "eval/report/timeline.h"
#include "eval/report/topdown.h"
#include "eval/report/world_picture.h"

namespace seekbench::eval {

void WriteEpisodeFiles(const EpisodeTrace& trace, const scenarios::SuiteVariant& variant,
                       const std::string& policy, long long seed, const AgentModels& models,
                       const ReplayRecorder* replay, bool pictures, const std::string& base) {
  // What the agent believed at the end: its world model.
  WriteFileAtomically(base + ".world.json", trace.world_model.ToJson() + "\n");
  // The executive's timeline, one event a line, next to the picture.
  WriteTimeline(trace, base + ".timeline.txt");
  // Enough to replay the episode (video, view) without re-running the stack.
  if (replay) {
    replay->Write(base + ".replay", scenarios::ResolvedYaml(variant.scenario), seed, policy,
                  variant.id, trace);
  }
  // The PLSA's buffer curve (thesis ch. 4 Fig. 9), from what the robot learned.
  if (models.words && !trace.learned_images.empty()) {
    WriteBufferCsv(BufferCurve(trace, *models.words), trace.spec, base + ".buffer.csv");
  }
  if (!pictures) return;
  const std::string title = variant.id + " / " + policy + " / seed " + std::to_string(seed);
  WriteWorldModelPicture(trace.world_model, trace.spec.footprint,
                         title + ": the agent's world model", base + ".world.png");
  WriteTopDown(trace, title, base + ".png");
}

}  // namespace seekbench::eval
