#pragma once
// Deterministic random streams. Every random draw in omniumi comes from a generator seeded by
// DeriveSeed(suite seed, episode index, stream name), so results never depend on thread count,
// scheduling or the order in which streams are created.

#include <cmath>
#include <cstdint>
#include <random>
#include <string_view>

namespace omniumi::core {

// 64-bit FNV-1a over bytes; also used to hash state trajectories for determinism checks.
std::uint64_t Fnv1a(const void* data, std::size_t size, std::uint64_t h = 14695981039346656037ULL);

// SplitMix64 finaliser: a bijective mixer of 64-bit values. Over a counter (key + i) it is a
// counter-based generator (Java's SplittableRandom): value i needs no other.
constexpr std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Standard normal draws for bulk use (per-pixel image noise): 64 random bits through a table of
// the inverse normal CDF at 2^16 + 1 quantiles, linear between them. Branch-free and a few ns a
// draw; the distribution matches N(0, 1) to a CDF error below 2^-16 with tails cut at
// +-4.4 sigma (tested: moments and a Kolmogorov-Smirnov bound).
const float* NormalQuantileTable();  // 2^16 + 1 entries
inline float NormalFromBits(std::uint64_t bits) {
  const float* t = NormalQuantileTable();
  const auto i = static_cast<std::uint32_t>(bits >> 48);
  const float frac = static_cast<float>((bits >> 24) & 0xFFFFFFu) * 0x1.0p-24f;
  return t[i] + frac * (t[i + 1] - t[i]);
}
// Inverse of the standard normal CDF, p in (0, 1) (Acklam's approximation, one Halley step).
double InverseNormalCdf(double p);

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

// Events of a Poisson process of rate_hz, each lasting an exponential time of mean duration_s,
// never overlapping (an event due while one lasts begins when it ends): the injected device
// faults. Active(t), asked with non-decreasing t, says whether an event lasts at t and sets
// *began on the tick one begins, for the caller's own draws about it (from rng()). A rate of 0
// draws nothing. Allocation-free.
class PoissonEvents {
 public:
  PoissonEvents(double rate_hz, double duration_s, Rng rng);
  [[nodiscard]] bool enabled() const { return rate_hz_ > 0.0; }
  bool Active(double t, bool* began = nullptr);
  [[nodiscard]] long events() const { return events_; }
  Rng& rng() { return rng_; }

 private:
  double Exponential(double mean) { return -std::log1p(-rng_.Uniform()) * mean; }
  double rate_hz_, duration_s_;
  Rng rng_;
  double next_ = 0.0, end_ = -1.0, t_ = -1.0;
  bool on_ = false;
  long events_ = 0;
};

}  // namespace omniumi::core
