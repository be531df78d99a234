#include "eval/report/timeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"

namespace seekbench::eval {
namespace {

void WriteEvent(const EpisodeTrace& trace, const planning::AgentEvent& ev, std::ostream& tl) {
  char buf[192];
  std::snprintf(buf, sizeof(buf), "  %8.2f s  ", ev.stamp_s);
  tl << buf << planning::EventTypeName(ev.type);
  if (ev.table >= 0) tl << " table " << trace.spec.tables[ev.table].name;
  if (!ev.detail.empty()) tl << ": " << ev.detail;
  if (ev.type == planning::EventType::kArrived) {
    // Localization error (odometry vs truth) at this moment.
    for (const auto& smp : trace.trajectory) {
      if (smp.stamp_s + 1e-9 < ev.stamp_s) continue;
      std::snprintf(buf, sizeof(buf),
                    " (odometry error %.3f m, %.3f rad; localization error %.3f m, %.3f rad)",
                    (smp.truth.position() - smp.odometry.position()).norm(),
                    std::abs(WrapAngle(smp.truth.yaw_rad - smp.odometry.yaw_rad)),
                    (smp.truth.position() - smp.estimate.position()).norm(),
                    std::abs(WrapAngle(smp.truth.yaw_rad - smp.estimate.yaw_rad)));
      tl << buf;
      break;
    }
  }
  if (ev.type == planning::EventType::kFound) {
    std::snprintf(buf, sizeof(buf), " at (%.3f, %.3f, %.3f)", ev.position_W.x(), ev.position_W.y(),
                  ev.position_W.z());
    tl << buf;
  }
  tl << "\n";
}

}  // namespace

void WriteTimeline(const EpisodeTrace& trace, const std::string& path) {
  std::ostringstream tl;
  if (trace.max_uncarried_objects > 0) {
    tl << "note: up to " << trace.max_uncarried_objects
       << " objects near the robot had no carrier and did not collide"
          " (raise sim.max_simulated_objects)\n";
  }
  const std::size_t first_query_event =
      trace.queries.empty() ? trace.events.size() : trace.queries.front().first_event;
  if (trace.passive_end_s > trace.passive_start_s) {
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  "passive learning: %.1f s, %zu pictures taught the semantic memory, %d "
                  "collisions\n",
                  trace.passive_end_s - trace.passive_start_s, trace.learned_images.size(),
                  trace.passive_collisions);
    tl << buf;
  }
  for (std::size_t e = 0; e < first_query_event; ++e) WriteEvent(trace, trace.events[e], tl);
  for (const auto& q : trace.queries) {
    tl << "query " << q.index + 1 << ": " << q.category << " (" << q.target_object << " on table "
       << trace.spec.tables[q.target_table].name << ") -> " << q.outcome
       << (q.failure_detail.empty() ? "" : " (" + q.failure_detail + ")") << "\n";
    if (q.stages.picked_s || q.stages.grasp_attempts > 0) {
      auto stage = [](const std::optional<double>& s) {
        if (!s) return std::string("-");
        char buf[32];
        std::snprintf(buf, sizeof(buf), "%.1f s", *s);
        return std::string(buf);
      };
      tl << "  stages (judge): picked " << stage(q.stages.picked_s) << ", carried "
         << stage(q.stages.carried_s) << ", delivered " << stage(q.stages.delivered_s) << "; "
         << q.stages.grasp_attempts << " grasp attempts, " << q.stages.drops << " drops, "
         << q.stages.arm_collisions << " arm contacts\n";
    }
    // The judge's notes (collisions, the target's pick and drops) among the agent's events.
    std::vector<std::pair<double, std::string>> notes;
    for (const auto& [t, what] : q.collision_log)
      notes.emplace_back(t, "collision (judge): " + what);
    notes.insert(notes.end(), q.stage_log.begin(), q.stage_log.end());
    std::stable_sort(notes.begin(), notes.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::size_t next_note = 0;
    auto notes_until = [&](double stamp) {
      for (; next_note < notes.size() && notes[next_note].first <= stamp; ++next_note) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "  %8.2f s  ", notes[next_note].first);
        tl << buf << notes[next_note].second << "\n";
      }
    };
    for (std::size_t e = q.first_event; e < q.end_event; ++e) {
      notes_until(trace.events[e].stamp_s);
      WriteEvent(trace, trace.events[e], tl);
    }
    notes_until(std::numeric_limits<double>::infinity());
  }
  WriteFileAtomically(path, tl.str());
}

}  // namespace seekbench::eval
