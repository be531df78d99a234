#pragma once
/// The RNG tree (DESIGN.md): suite seed -> episode seed -> named children. Every consumer
/// receives its generator as an argument; there is no global or time-based seed.

#include <cstdint>
#include <random>
#include <string_view>

namespace seekbench {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : seed_(seed), engine_(seed) {}

  /// A child generator whose stream depends only on this generator's seed and `name`,
  /// not on how many numbers this one has drawn.
  Rng Child(std::string_view name) const;
  std::uint64_t seed() const { return seed_; }

  double Uniform(double lo, double hi);
  /// Box-Muller: each pair of uniforms gives two normals, the second kept for the next call.
  double Normal(double mean, double stddev);
  /// Uniform integer in [lo, hi].
  int UniformInt(int lo, int hi);
  std::mt19937_64& engine() { return engine_; }

 private:
  std::uint64_t seed_;
  std::mt19937_64 engine_;
  double spare_normal_{0.0};
  bool has_spare_normal_{false};
};

/// 64-bit FNV-1a over bytes; used for config hashes and trajectory hashes.
std::uint64_t Fnv1a64(const void* data, std::size_t size, std::uint64_t h = 1469598103934665603ULL);

}  // namespace seekbench
