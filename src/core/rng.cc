#include "core/rng.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

namespace omniumi::core {

std::uint64_t Fnv1a(const void* data, std::size_t size, std::uint64_t h) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= bytes[i];
    h *= 1099511628211ULL;
  }
  return h;
}

double InverseNormalCdf(double p) {
  // P. J. Acklam's rational approximation (relative error 1.2e-9), refined by one Halley step
  // on erfc to full double precision.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double lo = 0.02425;
  double x = 0.0;
  if (p < lo || p > 1.0 - lo) {
    const double q = std::sqrt(-2.0 * std::log(p < lo ? p : 1.0 - p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    if (p > 1.0 - lo) x = -x;
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

const float* NormalQuantileTable() {
  // Quantiles at k / 2^16, the two ends at half a bin from 0 and 1 (+-4.42 sigma).
  // Static storage, filled once (thread-safe): no heap allocation, even on first use.
  constexpr int n = 1 << 16;
  static std::array<float, n + 1> table;
  static const bool filled = [] {
    for (int k = 0; k <= n; ++k) {
      const double p = std::clamp(static_cast<double>(k) / n, 0.5 / n, 1.0 - 0.5 / n);
      table[static_cast<std::size_t>(k)] = static_cast<float>(InverseNormalCdf(p));
    }
    return true;
  }();
  (void)filled;
  return table.data();
}

std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t episode, std::string_view stream) {
  const std::uint64_t h = Fnv1a(stream.data(), stream.size());
  return SplitMix64(SplitMix64(SplitMix64(seed) ^ episode) ^ h);
}

double Rng::Uniform() {
  // 53 random bits -> [0, 1).
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double Rng::Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

double Rng::Normal(double mean, double stddev) {
  if (has_spare_) {
    has_spare_ = false;
    return mean + stddev * spare_;
  }
  double u1 = Uniform();
  while (u1 <= 0.0) u1 = Uniform();
  const double u2 = Uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * std::numbers::pi * u2;
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return mean + stddev * r * std::cos(a);
}

PoissonEvents::PoissonEvents(double rate_hz, double duration_s, Rng rng)
    : rate_hz_(rate_hz), duration_s_(duration_s), rng_(std::move(rng)) {
  if (enabled()) next_ = Exponential(1.0 / rate_hz_);
}

bool PoissonEvents::Active(double t, bool* began) {
  if (began != nullptr) *began = false;
  if (!enabled()) return false;
  if (t == t_) return on_;  // asked again for the same tick: the same answer, no draws
  t_ = t;
  if (t >= next_ && t >= end_) {
    ++events_;
    end_ = t + Exponential(duration_s_);
    next_ = t + Exponential(1.0 / rate_hz_);
    if (began != nullptr) *began = true;
  }
  on_ = t < end_;
  return on_;
}

}  // namespace omniumi::core
