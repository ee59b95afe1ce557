#include "sensors/low_pass_filter.h"

#include <cmath>
#include <numbers>
#include <string>

namespace omniumi::sensors {

template <int N>
ButterworthLowPass<N>::ButterworthLowPass(const Spec& spec) {
  if (!(spec.sample_hz > 0.0) || !(spec.cutoff_hz > 0.0) ||
      !(spec.cutoff_hz < 0.5 * spec.sample_hz)) {
    throw core::UserError("low-pass filter: cutoff_hz " + std::to_string(spec.cutoff_hz) +
                          " must be in (0, sample_hz/2 = " + std::to_string(0.5 * spec.sample_hz) +
                          ")");
  }
  const double k = std::tan(std::numbers::pi * spec.cutoff_hz / spec.sample_hz);
  const double q = std::numbers::sqrt2;
  const double norm = 1.0 / (1.0 + q * k + k * k);
  b0_ = k * k * norm;
  b1_ = 2.0 * b0_;
  b2_ = b0_;
  a1_ = 2.0 * (k * k - 1.0) * norm;
  a2_ = (1.0 - q * k + k * k) * norm;
}

template <int N>
void ButterworthLowPass<N>::Reset(const Vec& x) {
  // Steady state for a constant input x.
  last_ = x;
  z1_ = x - b0_ * x;
  z2_ = b2_ * x - a2_ * x;
  primed_ = true;
}

template <int N>
core::Status ButterworthLowPass<N>::Update(const Vec& x, Vec* y) {
  if (!x.allFinite()) {
    *y = last_;
    return {core::StatusCode::kInvalidArgument, "low-pass filter: non-finite input rejected"};
  }
  if (!primed_) Reset(x);
  const Vec out = b0_ * x + z1_;
  z1_ = b1_ * x - a1_ * out + z2_;
  z2_ = b2_ * x - a2_ * out;
  last_ = out;
  *y = out;
  return core::Status::Ok();
}

template class ButterworthLowPass<1>;
template class ButterworthLowPass<3>;
template class ButterworthLowPass<6>;

}  // namespace omniumi::sensors
