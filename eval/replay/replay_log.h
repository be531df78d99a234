#pragma once
/// episodes/<id>.replay: what an episode did, enough to replay it without re-running the stack.
/// The home is regenerated from the stored scenario and seed (deterministically); the file holds
/// the simulator's visible state (qpos, and the mocap poses of resting objects) at a fixed rate,
/// the queries, and the executive's events. Frames are delta-encoded: each stores only the
/// values that changed (float32), so a frame of a driving robot is ~100 bytes.
///
/// Optionally (ReplayRecorder::RecordObservation) it also holds the sensor data the agent
/// received: every RGB-D frame (RGB as JPEG, depth as a 16-bit PNG in millimetres) and every
/// base-laser scan and tilting-laser line (ranges in millimetres).
///
/// Layout (little-endian): "SBRP" u32 version; u32 nq, nmocap; f64 rate_hz; then sections,
/// each a u32 tag and a u64 byte length: META, QUERIES, EVENTS, FRAMES, and optionally
/// CAMERA and SCANS. Readers skip sections they do not know.

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"
#include "eval/episode/episode.h"

struct mjModel_;
struct mjData_;

namespace seekbench::eval {

/// One replayed instant: the full state after decoding.
struct ReplayState {
  double stamp_s{0};
  std::vector<float> qpos;        // nq
  std::vector<float> mocap_pos;   // 3 x nmocap
  std::vector<float> mocap_quat;  // 4 x nmocap
};

struct ReplayQuery {
  int index{0};
  std::string request, category, outcome;
  int target_index{-1}, target_table{-1};
  double start_s{0}, end_s{0};
};

struct ReplayEvent {
  double stamp_s{0};
  std::string type, detail;
  int table{-1};
};

/// A recorded RGB-D frame, still encoded (DecodeCameraFrame decodes it).
struct ReplayCameraFrame {
  double stamp_s{0};
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_BC{Eigen::Isometry3d::Identity()};
  std::string rgb_jpeg, depth_png;
};

/// A recorded laser scan: the base laser's, or a tilting-laser line (`tilt` set).
struct ReplayScan {
  LaserScan scan;  // ranges to the millimetre; above range_max_m: no return
  bool tilt{false};
  double tilt_rad{0};
  Eigen::Isometry3d X_BL{Eigen::Isometry3d::Identity()};
};

struct ReplayLog {
  std::string scenario_yaml;  // the resolved scenario the episode ran
  long long seed{0};
  std::string policy, variant;
  double rate_hz{10.0};
  int nq{0}, nmocap{0};
  double passive_start_s{0}, passive_end_s{0};
  std::vector<ReplayQuery> queries;
  std::vector<ReplayEvent> events;
  std::vector<ReplayState> frames;        // decoded, in time order
  std::vector<ReplayCameraFrame> camera;  // empty unless sensor frames were recorded
  std::vector<ReplayScan> scans;          // base scans and tilt lines, in time order

  /// The query being asked at `t` (-1: the passive phase or between queries).
  int QueryAt(double t) const;
  /// The last event at or before `t`, or null.
  const ReplayEvent* EventAt(double t) const;
  /// The frame at or before `t` (the first for earlier t).
  std::size_t FrameAt(double t) const;
  /// The recorded camera frame at or before `t`, or null (none recorded yet).
  const ReplayCameraFrame* CameraAt(double t) const;
};

/// The RGB-D frame as the agent received it, depth rounded to the millimetre.
/// @throws std::runtime_error if an image does not decode.
RgbdFrame DecodeCameraFrame(const ReplayCameraFrame& frame);

/// Records the world's state every 1/rate_hz of sim time (call after each control tick).
class ReplayRecorder {
 public:
  explicit ReplayRecorder(double rate_hz) : rate_hz_(rate_hz) {}
  void Record(const mjModel_* m, const mjData_* d, double stamp_s);
  /// Keeps the observation's RGB-D frame and scans (EpisodeHooks::on_observation).
  void RecordObservation(const Observation& obs);
  /// Writes the file atomically with the episode's queries and events.
  /// @throws std::runtime_error if it cannot be written.
  void Write(const std::string& path, const std::string& scenario_yaml, long long seed,
             const std::string& policy, const std::string& variant,
             const EpisodeTrace& trace) const;
  std::size_t frames() const { return frames_; }
  std::size_t camera_frames() const { return camera_frames_; }

 private:
  double rate_hz_;
  double next_s_{0.0};
  int nq_{0}, nmocap_{0};
  std::vector<float> last_;  // qpos, mocap_pos, mocap_quat of the last frame
  std::string frames_bytes_;
  std::size_t frames_{0};
  std::string camera_bytes_, scan_bytes_;
  std::size_t camera_frames_{0}, scans_{0};
};

/// @throws std::runtime_error naming the file for a missing, truncated or foreign file.
ReplayLog ReadReplayLog(const std::string& path);

/// Puts `state` into `d` (qpos, mocap) and runs the kinematics, so the scene can be drawn.
/// @throws std::invalid_argument if the model's sizes differ from the log's.
void ApplyReplayState(const ReplayState& state, const mjModel_* m, mjData_* d);

}  // namespace seekbench::eval
