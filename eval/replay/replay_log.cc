#include "eval/replay/replay_log.h"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"

namespace seekbench::eval {
namespace {

constexpr char kMagic[4] = {'S', 'B', 'R', 'P'};
constexpr std::uint32_t kVersion = 1;
enum Tag : std::uint32_t {
  kMeta = 1,
  kQueries = 2,
  kEvents = 3,
  kFrames = 4,
  kCamera = 5,
  kScans = 6
};
constexpr int kJpegQuality = 90;
constexpr std::uint16_t kNoRange = 0xFFFF;  // a range that does not fit 16 bits of millimetres

template <class T>
void Put(std::string* out, T v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof(v));
}
void PutString(std::string* out, const std::string& s) {
  Put<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
  out->append(s);
}

// Reads what Put wrote; every read checks the bounds.
class Reader {
 public:
  Reader(const std::string& data, std::string path) : data_(data), path_(std::move(path)) {}
  template <class T>
  T Get() {
    Need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string GetString() {
    const auto n = Get<std::uint32_t>();
    Need(n);
    std::string s = data_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::string GetBytes(std::size_t n) {
    Need(n);
    std::string s = data_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool done() const { return at_ >= data_.size(); }
  /// `count`, read from the log, checked against what is left: `count` records of at least
  /// `bytes_each` bytes must fit (so that no count from a corrupt log reserves memory).
  std::uint64_t Count(std::uint64_t count, std::size_t bytes_each) const {
    if (count > (data_.size() - at_) / bytes_each) {
      throw std::runtime_error(path_ + ": replay log corrupt (" + std::to_string(count) +
                               " records of at least " + std::to_string(bytes_each) +
                               " bytes in the " + std::to_string(data_.size() - at_) + " left)");
    }
    return count;
  }

 private:
  void Need(std::size_t n) const {
    if (n > data_.size() - at_) {
      throw std::runtime_error(path_ + ": truncated replay log (needs " + std::to_string(n) +
                               " bytes at offset " + std::to_string(at_) + ")");
    }
  }
  const std::string& data_;
  std::string path_;
  std::size_t at_{0};
};

void PutPose(std::string* out, const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  for (int i = 0; i < 3; ++i) Put<double>(out, X.translation()[i]);
  for (const double v : {q.w(), q.x(), q.y(), q.z()}) Put<double>(out, v);
}
Eigen::Isometry3d GetPose(Reader* r) {
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) p[i] = r->Get<double>();
  const double w = r->Get<double>(), x = r->Get<double>(), y = r->Get<double>(),
               z = r->Get<double>();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = p;
  return X;
}

void PutScan(std::string* out, const LaserScan& scan) {
  Put<double>(out, scan.stamp_s);
  Put<double>(out, scan.angle_min_rad);
  Put<double>(out, scan.angle_increment_rad);
  Put<double>(out, scan.range_max_m);
  Put<std::uint32_t>(out, static_cast<std::uint32_t>(scan.ranges_m.size()));
  for (const float r : scan.ranges_m) {
    const double mm = std::round(1000.0 * r);
    Put<std::uint16_t>(out, std::isfinite(r) && mm >= 0 && mm < kNoRange
                                ? static_cast<std::uint16_t>(mm)
                                : kNoRange);
  }
}
LaserScan GetScan(Reader* r) {
  LaserScan scan;
  scan.stamp_s = r->Get<double>();
  scan.angle_min_rad = r->Get<double>();
  scan.angle_increment_rad = r->Get<double>();
  scan.range_max_m = r->Get<double>();
  const auto n = r->Count(r->Get<std::uint32_t>(), sizeof(std::uint16_t));
  scan.ranges_m.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto mm = r->Get<std::uint16_t>();
    scan.ranges_m.push_back(mm == kNoRange ? std::numeric_limits<float>::infinity()
                                           : static_cast<float>(mm / 1000.0));
  }
  return scan;
}

std::vector<float> StateOf(const mjModel* m, const mjData* d) {
  std::vector<float> s;
  s.reserve(m->nq + 7 * m->nmocap);
  for (int i = 0; i < m->nq; ++i) s.push_back(static_cast<float>(d->qpos[i]));
  for (int i = 0; i < 3 * m->nmocap; ++i) s.push_back(static_cast<float>(d->mocap_pos[i]));
  for (int i = 0; i < 4 * m->nmocap; ++i) s.push_back(static_cast<float>(d->mocap_quat[i]));
  return s;
}

}  // namespace

int ReplayLog::QueryAt(double t) const {
  for (const auto& q : queries) {
    if (t >= q.start_s && t <= q.end_s) return q.index;
  }
  return -1;
}

const ReplayEvent* ReplayLog::EventAt(double t) const {
  const ReplayEvent* last = nullptr;
  for (const auto& e : events) {
    if (e.stamp_s > t) break;
    last = &e;
  }
  return last;
}

std::size_t ReplayLog::FrameAt(double t) const {
  const auto it = std::upper_bound(frames.begin(), frames.end(), t,
                                   [](double v, const ReplayState& s) { return v < s.stamp_s; });
  return it == frames.begin() ? 0 : static_cast<std::size_t>(it - frames.begin() - 1);
}

void ReplayRecorder::Record(const mjModel_* m, const mjData_* d, double stamp_s) {
  if (rate_hz_ <= 0.0 || stamp_s + 1e-9 < next_s_) return;
  next_s_ = stamp_s + 1.0 / rate_hz_;
  const std::vector<float> s = StateOf(m, d);
  if (last_.empty()) {
    if (s.size() > 65535)
      throw std::runtime_error("replay log: the state has more than 65535 values");
    nq_ = m->nq;
    nmocap_ = m->nmocap;
    last_.assign(s.size(), std::nanf(""));  // the first frame stores everything
  }
  std::vector<std::uint32_t> changed;
  for (std::uint32_t i = 0; i < s.size(); ++i) {
    if (!(s[i] == last_[i])) changed.push_back(i);
  }
  Put<double>(&frames_bytes_, stamp_s);
  Put<std::uint32_t>(&frames_bytes_, static_cast<std::uint32_t>(changed.size()));
  for (const std::uint32_t i : changed) {
    Put<std::uint16_t>(&frames_bytes_, static_cast<std::uint16_t>(i));
    Put<float>(&frames_bytes_, s[i]);
  }
  last_ = s;
  ++frames_;
}

const ReplayCameraFrame* ReplayLog::CameraAt(double t) const {
  const auto it =
      std::upper_bound(camera.begin(), camera.end(), t,
                       [](double v, const ReplayCameraFrame& f) { return v < f.stamp_s; });
  return it == camera.begin() ? nullptr : &*(it - 1);
}

RgbdFrame DecodeCameraFrame(const ReplayCameraFrame& frame) {
  RgbdFrame f;
  f.stamp_s = frame.stamp_s;
  f.intrinsics = frame.intrinsics;
  f.X_BC = frame.X_BC;
  const auto bytes = [](const std::string& s) {
    return cv::Mat(1, static_cast<int>(s.size()), CV_8U, const_cast<char*>(s.data()));
  };
  const cv::Mat bgr = cv::imdecode(bytes(frame.rgb_jpeg), cv::IMREAD_COLOR);
  const cv::Mat mm = cv::imdecode(bytes(frame.depth_png), cv::IMREAD_ANYDEPTH);
  if (bgr.empty() || bgr.type() != CV_8UC3 || mm.empty() || mm.type() != CV_16U ||
      mm.size() != bgr.size()) {
    throw std::runtime_error("replay log: a camera frame at t = " + std::to_string(frame.stamp_s) +
                             " s does not decode");
  }
  f.rgb.width = f.depth.width = bgr.cols;
  f.rgb.height = f.depth.height = bgr.rows;
  f.rgb.data.resize(3 * bgr.total());
  f.depth.depth_m.resize(mm.total());
  cv::cvtColor(bgr, cv::Mat(bgr.size(), CV_8UC3, f.rgb.data.data()), cv::COLOR_BGR2RGB);
  mm.convertTo(cv::Mat(mm.size(), CV_32F, f.depth.depth_m.data()), CV_32F, 0.001);
  return f;
}

void ReplayRecorder::RecordObservation(const Observation& obs) {
  if (!obs.base_scan.ranges_m.empty()) {
    Put<std::uint8_t>(&scan_bytes_, 0);
    PutScan(&scan_bytes_, obs.base_scan);
    ++scans_;
  }
  for (const TiltScanLine& line : obs.tilt_lines) {
    Put<std::uint8_t>(&scan_bytes_, 1);
    PutScan(&scan_bytes_, line.scan);
    Put<double>(&scan_bytes_, line.tilt_rad);
    PutPose(&scan_bytes_, line.X_BL);
    ++scans_;
  }
  if (!obs.rgbd) return;
  const RgbdFrame& f = *obs.rgbd;
  cv::Mat bgr, mm;  // depth in millimetres, rounded (no return stays 0)
  cv::cvtColor(
      cv::Mat(f.rgb.height, f.rgb.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data.data())),
      bgr, cv::COLOR_RGB2BGR);
  cv::Mat(f.depth.height, f.depth.width, CV_32F, const_cast<float*>(f.depth.depth_m.data()))
      .convertTo(mm, CV_16U, 1000.0);
  std::vector<std::uint8_t> jpeg, png;
  if (!cv::imencode(".jpg", bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, kJpegQuality}) ||
      !cv::imencode(".png", mm, png)) {
    throw std::runtime_error(
        "replay log: cannot encode the camera frame at t = " + std::to_string(f.stamp_s) + " s");
  }
  Put<double>(&camera_bytes_, f.stamp_s);
  for (const double v : {f.intrinsics.fx, f.intrinsics.fy, f.intrinsics.cx, f.intrinsics.cy})
    Put<double>(&camera_bytes_, v);
  Put<std::int32_t>(&camera_bytes_, f.intrinsics.width);
  Put<std::int32_t>(&camera_bytes_, f.intrinsics.height);
  PutPose(&camera_bytes_, f.X_BC);
  PutString(&camera_bytes_, std::string(jpeg.begin(), jpeg.end()));
  PutString(&camera_bytes_, std::string(png.begin(), png.end()));
  ++camera_frames_;
}

void ReplayRecorder::Write(const std::string& path, const std::string& scenario_yaml,
                           long long seed, const std::string& policy, const std::string& variant,
                           const EpisodeTrace& trace) const {
  std::string out(kMagic, 4);
  Put<std::uint32_t>(&out, kVersion);
  Put<std::uint32_t>(&out, static_cast<std::uint32_t>(nq_));
  Put<std::uint32_t>(&out, static_cast<std::uint32_t>(nmocap_));
  Put<double>(&out, rate_hz_);
  const auto section = [&out](Tag tag, const std::string& body) {
    Put<std::uint32_t>(&out, tag);
    Put<std::uint64_t>(&out, body.size());
    out += body;
  };
  std::string meta;
  PutString(&meta, scenario_yaml);
  Put<std::int64_t>(&meta, seed);
  PutString(&meta, policy);
  PutString(&meta, variant);
  Put<double>(&meta, trace.passive_start_s);
  Put<double>(&meta, trace.passive_end_s);
  section(kMeta, meta);
  std::string queries;
  Put<std::uint32_t>(&queries, static_cast<std::uint32_t>(trace.queries.size()));
  for (const auto& q : trace.queries) {
    Put<std::int32_t>(&queries, q.index);
    PutString(&queries, q.request);
    PutString(&queries, q.category);
    PutString(&queries, q.outcome);
    Put<std::int32_t>(&queries, q.target_index);
    Put<std::int32_t>(&queries, q.target_table);
    Put<double>(&queries, q.start_s);
    Put<double>(&queries, q.end_s);
  }
  section(kQueries, queries);
  std::string events;
  Put<std::uint32_t>(&events, static_cast<std::uint32_t>(trace.events.size()));
  for (const auto& e : trace.events) {
    Put<double>(&events, e.stamp_s);
    PutString(&events, planning::EventTypeName(e.type));
    PutString(&events, e.detail);
    Put<std::int32_t>(&events, e.table);
  }
  section(kEvents, events);
  // A section of `count` records: the count, then the records' bytes.
  const auto records = [&section](Tag tag, std::uint64_t count, const std::string& bytes) {
    std::string body;
    Put<std::uint64_t>(&body, count);
    section(tag, body + bytes);
  };
  records(kFrames, frames_, frames_bytes_);
  if (camera_frames_ > 0) records(kCamera, camera_frames_, camera_bytes_);
  if (scans_ > 0) records(kScans, scans_, scan_bytes_);
  WriteFileAtomically(path, out);
}

ReplayLog ReadReplayLog(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw std::runtime_error(path + ": no replay log there");
  std::stringstream ss;
  ss << is.rdbuf();
  const std::string data = ss.str();
  Reader r(data, path);
  if (data.size() < 4 || std::memcmp(data.data(), kMagic, 4) != 0) {
    throw std::runtime_error(path + ": not a seekbench replay log");
  }
  r.GetBytes(4);
  if (const auto v = r.Get<std::uint32_t>(); v != kVersion) {
    throw std::runtime_error(path + ": replay log version " + std::to_string(v) + ", expected " +
                             std::to_string(kVersion));
  }
  ReplayLog log;
  const std::uint32_t nq = r.Get<std::uint32_t>(), nmocap = r.Get<std::uint32_t>();
  // A home's model has some tens of joint positions and mocap bodies: far below these, which
  // bound what a frame expands to (its delta-encoded bytes may be few).
  if (nq > (1u << 12) || nmocap > (1u << 12)) {
    throw std::runtime_error(path + ": replay log corrupt (" + std::to_string(nq) +
                             " joint positions, " + std::to_string(nmocap) + " mocap bodies)");
  }
  log.nq = static_cast<int>(nq);
  log.nmocap = static_cast<int>(nmocap);
  log.rate_hz = r.Get<double>();
  const std::size_t n = static_cast<std::size_t>(log.nq) + 7 * static_cast<std::size_t>(log.nmocap);
  while (!r.done()) {
    const auto tag = r.Get<std::uint32_t>();
    const auto size = r.Get<std::uint64_t>();
    const std::string body = r.GetBytes(size);
    Reader b(body, path);
    if (tag == kMeta) {
      log.scenario_yaml = b.GetString();
      log.seed = b.Get<std::int64_t>();
      log.policy = b.GetString();
      log.variant = b.GetString();
      log.passive_start_s = b.Get<double>();
      log.passive_end_s = b.Get<double>();
    } else if (tag == kQueries) {
      const auto count = b.Get<std::uint32_t>();
      for (std::uint32_t i = 0; i < count; ++i) {
        ReplayQuery q;
        q.index = b.Get<std::int32_t>();
        q.request = b.GetString();
        q.category = b.GetString();
        q.outcome = b.GetString();
        q.target_index = b.Get<std::int32_t>();
        q.target_table = b.Get<std::int32_t>();
        q.start_s = b.Get<double>();
        q.end_s = b.Get<double>();
        log.queries.push_back(q);
      }
    } else if (tag == kEvents) {
      const auto count = b.Get<std::uint32_t>();
      for (std::uint32_t i = 0; i < count; ++i) {
        ReplayEvent e;
        e.stamp_s = b.Get<double>();
        e.type = b.GetString();
        e.detail = b.GetString();
        e.table = b.Get<std::int32_t>();
        log.events.push_back(e);
      }
    } else if (tag == kFrames) {
      const auto count = b.Count(b.Get<std::uint64_t>(), sizeof(double) + sizeof(std::uint32_t));
      std::vector<float> state(n, 0.0f);
      log.frames.reserve(count);
      for (std::uint64_t f = 0; f < count; ++f) {
        ReplayState s;
        s.stamp_s = b.Get<double>();
        const auto changed = b.Get<std::uint32_t>();
        for (std::uint32_t k = 0; k < changed; ++k) {
          const auto i = b.Get<std::uint16_t>();
          const float v = b.Get<float>();
          if (i >= n) throw std::runtime_error(path + ": replay frame index out of range");
          state[i] = v;
        }
        s.qpos.assign(state.begin(), state.begin() + log.nq);
        s.mocap_pos.assign(state.begin() + log.nq, state.begin() + log.nq + 3 * log.nmocap);
        s.mocap_quat.assign(state.begin() + log.nq + 3 * log.nmocap, state.end());
        log.frames.push_back(std::move(s));
      }
    } else if (tag == kCamera) {
      const auto count = b.Get<std::uint64_t>();
      for (std::uint64_t i = 0; i < count; ++i) {
        ReplayCameraFrame f;
        f.stamp_s = b.Get<double>();
        f.intrinsics.fx = b.Get<double>();
        f.intrinsics.fy = b.Get<double>();
        f.intrinsics.cx = b.Get<double>();
        f.intrinsics.cy = b.Get<double>();
        f.intrinsics.width = b.Get<std::int32_t>();
        f.intrinsics.height = b.Get<std::int32_t>();
        f.X_BC = GetPose(&b);
        f.rgb_jpeg = b.GetString();
        f.depth_png = b.GetString();
        log.camera.push_back(std::move(f));
      }
    } else if (tag == kScans) {
      const auto count = b.Get<std::uint64_t>();
      for (std::uint64_t i = 0; i < count; ++i) {
        ReplayScan s;
        s.tilt = b.Get<std::uint8_t>() != 0;
        s.scan = GetScan(&b);
        if (s.tilt) {
          s.tilt_rad = b.Get<double>();
          s.X_BL = GetPose(&b);
        }
        log.scans.push_back(std::move(s));
      }
    }  // Unknown sections are skipped: later versions may add some.
  }
  if (log.frames.empty()) throw std::runtime_error(path + ": replay log has no frames");
  return log;
}

void ApplyReplayState(const ReplayState& state, const mjModel_* m, mjData_* d) {
  if (static_cast<int>(state.qpos.size()) != m->nq ||
      static_cast<int>(state.mocap_pos.size()) != 3 * m->nmocap) {
    throw std::invalid_argument("replay log: the model has nq " + std::to_string(m->nq) +
                                ", nmocap " + std::to_string(m->nmocap) + "; the log " +
                                std::to_string(state.qpos.size()) + ", " +
                                std::to_string(state.mocap_pos.size() / 3));
  }
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = state.qpos[i];
  for (int i = 0; i < 3 * m->nmocap; ++i) d->mocap_pos[i] = state.mocap_pos[i];
  for (int i = 0; i < 4 * m->nmocap; ++i) d->mocap_quat[i] = state.mocap_quat[i];
  d->time = state.stamp_s;
  mj_kinematics(m, d);
  mj_camlight(m, d);
}

}  // namespace seekbench::eval
