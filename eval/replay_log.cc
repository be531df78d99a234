#include "eval/replay_log.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace seekbench::eval {
namespace {

constexpr char kMagic[4] = {'S', 'B', 'R', 'P'};
constexpr std::uint32_t kVersion = 1;
enum Tag : std::uint32_t { kMeta = 1, kQueries = 2, kEvents = 3, kFrames = 4 };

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

 private:
  void Need(std::size_t n) const {
    if (at_ + n > data_.size()) {
      throw std::runtime_error(path_ + ": truncated replay log (needs " + std::to_string(n) +
                               " bytes at offset " + std::to_string(at_) + ")");
    }
  }
  const std::string& data_;
  std::string path_;
  std::size_t at_{0};
};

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
    PutString(&events, e.type);
    PutString(&events, e.detail);
    Put<std::int32_t>(&events, e.table);
  }
  section(kEvents, events);
  std::string frames;
  Put<std::uint64_t>(&frames, frames_);
  frames += frames_bytes_;
  section(kFrames, frames);
  {
    std::ofstream os(path + ".tmp", std::ios::binary);
    os << out;
    if (!os) throw std::runtime_error("cannot write " + path);
  }
  std::filesystem::rename(path + ".tmp", path);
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
  log.nq = static_cast<int>(r.Get<std::uint32_t>());
  log.nmocap = static_cast<int>(r.Get<std::uint32_t>());
  log.rate_hz = r.Get<double>();
  const std::size_t n = log.nq + 7 * log.nmocap;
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
      const auto count = b.Get<std::uint64_t>();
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
