// `seekbench video`: an episode replayed from its log (episodes/<id>.replay), off-screen: a
// third-person camera following the robot, the head camera as an inset, and an overlay with
// the query, policy, current action and sim time. No part of the stack runs again. A log with
// sensor frames (run --log-sensors) shows the head camera's last recorded frame, as the agent
// received it, instead of rendering one.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <opencv2/imgproc.hpp>

#include "eval/cli/verbs.h"
#include "eval/episode/episode.h"
#include "eval/episode/load.h"
#include "eval/replay/replay_log.h"
#include "eval/replay/replay_scene.h"
#include "robots/shelly.h"
#include "sim/renderer.h"
#include "sim/video.h"
#include "sim/world.h"

namespace seekbench::eval {
namespace fs = std::filesystem;

int VideoVerb(const VideoArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  ReplayScene scene(a.dir, a.episode, a.width, a.height);
  const double log0 = scene.log.frames.front().stamp_s, log1 = scene.log.frames.back().stamp_s;
  const double t0 = a.from_s >= 0.0 ? a.from_s : log0, t1 = a.to_s >= 0.0 ? a.to_s : log1;
  if (t0 >= t1 || t0 > log1 || t1 < log0) {
    char why[160];
    std::snprintf(why, sizeof(why), "--from %g --to %g: expected a span inside the log's %g..%g s",
                  t0, t1, log0, log1);
    throw std::runtime_error(why);
  }
  const sim::GlBackend backend =
      sim::ParseGlBackend(a.backend.empty() ? scene.scenario.sim.render_backend : a.backend);
  const mjModel* m = scene.world->model();
  mjData* d = scene.world->data();
  const int inset_w = a.width / 3 / 4 * 4, inset_h = inset_w * 3 / 4;
  sim::Renderer main(m, backend, a.width, a.height);
  sim::Renderer head(m, backend, inset_w, inset_h);
  const int head_camera = scene.world->CameraId(robots::ShellyNames::kCamera);
  sim::VideoWriter video(a.out, a.fps, a.width, a.height);
  double azimuth = std::nan("");
  sim::RenderedFrame frame, inset;
  const ReplayCameraFrame* shown = nullptr;  // the recorded frame `recorded` holds
  cv::Mat recorded;
  RgbImage out;
  out.width = a.width;
  out.height = a.height;
  for (double t = t0; t <= t1 + 1e-9; t += a.speed / a.fps) {
    ApplyReplayState(scene.log.frames[scene.log.FrameAt(t)], m, d);
    const Pose2 base = scene.world->BasePose();
    // Behind the robot, turning smoothly after it.
    const double behind = base.yaw_rad * 180.0 / M_PI + 180.0;
    if (std::isnan(azimuth)) azimuth = behind;
    azimuth += std::remainder(behind - azimuth, 360.0) * 0.15;
    main.RenderOrbit(d, Eigen::Vector3d(base.x_m, base.y_m, 0.5), a.distance_m, azimuth, -58.0,
                     sim::RenderRequest{true, false, false}, &frame);
    cv::Mat img(a.height, a.width, CV_8UC3, frame.rgb.data.data());
    // The text at the top, where a player's controls do not cover it; the inset below it.
    const auto lines = OverlayLines(scene.log, t);
    const int line_h = std::max(18, a.height / 28);
    const int band_h = line_h * int(lines.size()) + 10;
    const cv::Rect where(a.width - inset_w - 10, std::min(band_h + 10, a.height - inset_h), inset_w,
                         inset_h);
    if (scene.log.camera.empty()) {
      head.Render(d, head_camera, sim::RenderRequest{true, false, false}, &inset);
      cv::Mat(inset_h, inset_w, CV_8UC3, inset.rgb.data.data()).copyTo(img(where));
    } else if (const ReplayCameraFrame* f = scene.log.CameraAt(t)) {
      if (f != shown) {
        RgbdFrame decoded = DecodeCameraFrame(*f);
        cv::resize(cv::Mat(decoded.rgb.height, decoded.rgb.width, CV_8UC3, decoded.rgb.data.data()),
                   recorded, cv::Size(inset_w, inset_h), 0, 0, cv::INTER_AREA);
        shown = f;
      }
      recorded.copyTo(img(where));
      char seen[48];
      std::snprintf(seen, sizeof(seen), "received at %.1f s", f->stamp_s);
      cv::rectangle(img, cv::Rect(where.x, where.y + where.height - 24, 150, 24),
                    cv::Scalar(0, 0, 0), cv::FILLED);
      cv::putText(img, seen, cv::Point(where.x + 6, where.y + where.height - 8),
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    } else {
      img(where).setTo(cv::Scalar(0, 0, 0));  // no frame received yet
    }
    cv::rectangle(img, where, cv::Scalar(255, 255, 255), 2);
    cv::rectangle(img, cv::Rect(0, 0, a.width, band_h), cv::Scalar(0, 0, 0), cv::FILLED);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      cv::putText(img, lines[i], cv::Point(10, line_h * int(i + 1) - 2), cv::FONT_HERSHEY_SIMPLEX,
                  line_h / 30.0, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
    out.data.assign(img.data, img.data + img.total() * 3);
    video.Add(out);
  }
  const int frames = video.frames();
  video.Close();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string inset_from =
      scene.log.camera.empty()
          ? "rendered"
          : "the " + std::to_string(scene.log.camera.size()) + " recorded frames";
  std::fprintf(stderr,
               "seekbench: wrote %s (%d frames at %.0f fps, %.1f s of sim time at %gx, %.1f s "
               "wall: %.1fx real time; head camera inset: %s)\n",
               a.out.c_str(), frames, a.fps, t1 - t0, a.speed, wall, (t1 - t0) / wall,
               inset_from.c_str());
  return 0;
}

}  // namespace seekbench::eval
