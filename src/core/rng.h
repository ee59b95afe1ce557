#pragma once
// Deterministic random streams. Every random draw in omniumi comes from a generator seeded by
// DeriveSeed(suite seed, episode index, stream name), so results never depend on thread count,
// scheduling or the order in which streams are created.

#include <cstdint>
#include <random>
#include <string_view>

namespace omniumi::core {

// 64-bit FNV-1a over bytes; also used to hash state trajectories for determinism checks.
std::uint64_t Fnv1a(const void* data, std::size_t size, std::uint64_t h = 14695981039346656037ULL);

// SplitMix64 finaliser: a bijective mixer of 64-bit values.
std::uint64_t SplitMix64(std::uint64_t x);

std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t episode, std::string_view stream);

// A seeded stream. Normal draws use Box-Muller on our own uniform mapping, so the sequence is
// the same with any standard library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  Rng(std::uint64_t seed, std::uint64_t episode, std::string_view stream)
      : engine_(DeriveSeed(seed, episode, stream)) {}

  double Uniform();                      // [0, 1)
  double Uniform(double lo, double hi);  // [lo, hi)
  double Normal(double mean = 0.0, double stddev = 1.0);

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace omniumi::core
