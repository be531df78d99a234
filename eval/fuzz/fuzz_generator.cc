// Scene parameters drawn from the input within their ranges (SceneParams::Serialize), generated,
// written as MJCF, compiled by MuJoCo and simulated for 0.5 s: never a crash. A home that cannot
// be laid out is refused (std::runtime_error); a simulation that diverges is a status, not a
// crash.
#include <iterator>
#include <type_traits>

#include "core/params.h"
#include "core/rng.h"
#include "eval/fuzz/fuzz_input.h"
#include "robots/shelly.h"
#include "scenes/generate.h"
#include "scenes/mjcf_writer.h"
#include "sim/world.h"

namespace {

// The input read as a stream of numbers; zeros once it ends.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint32_t Take(int n) {
    std::uint32_t v = 0;
    for (int i = 0; i < n; ++i) v = v << 8 | (at_ < size_ ? data_[at_++] : 0);
    return v;
  }
  double Unit() { return Take(2) / 65535.0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_{0};
};

// A params archive (core/params.h) that sets each field from the input within its range;
// strings and lists keep their defaults, names are picked among the allowed ones.
class FuzzedParams {
 public:
  static constexpr bool kReading = true;
  explicit FuzzedParams(Bytes* bytes) : bytes_(bytes) {}

  template <class T>
  void Visit(const char*, T* value) {
    if constexpr (std::is_same_v<T, bool>) *value = bytes_->Take(1) & 1;
  }
  template <class T>
  void Visit(const char*, T* value, T lo, T hi) {
    if constexpr (std::is_integral_v<T>) {
      const unsigned long long span = static_cast<unsigned long long>(hi - lo) + 1;
      *value = static_cast<T>(lo + static_cast<T>(bytes_->Take(4) % span));
    } else {
      *value = lo + (hi - lo) * bytes_->Unit();
    }
  }
  void VisitOneOf(const char*, std::string* value, const std::vector<std::string>& allowed) {
    *value = allowed[bytes_->Take(1) % allowed.size()];
  }
  template <class E>
  void VisitEnum(const char*, E* value, const seekbench::EnumNames<E>& names) {
    *value = names[bytes_->Take(1) % names.size()].second;
  }
  template <class E>
  void VisitEnumList(const char*, std::vector<E>*, const seekbench::EnumNames<E>&) {}
  template <class S>
  void Section(const char*, S* section) {
    section->Serialize(this);
  }
  void Require(bool ok, const char*, const std::string&) { ok_ = ok_ && ok; }
  bool Has(const char*) const { return true; }
  bool ok() const { return ok_; }

 private:
  Bytes* bytes_;
  bool ok_{true};
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace seekbench;
  Bytes bytes(data, size);
  scenes::SceneParams params;
  FuzzedParams archive(&bytes);
  params.Serialize(&archive);
  if (!archive.ok()) return 0;  // outside what the scenario reader accepts
  Rng rng(bytes.Take(4));
  fuzz::Refusing([&] {
    const robots::ShellyParams robot;
    const scenes::SceneSpec spec = scenes::Generate(params, &rng);
    scenes::MjcfOptions options;
    options.offscreen_width = 64;
    options.offscreen_height = 48;
    sim::World world(scenes::ToMjcf(spec, robot, options), robot);
    world.Step(static_cast<int>(0.5 / world.timestep_s()));
  });
  return 0;
}
