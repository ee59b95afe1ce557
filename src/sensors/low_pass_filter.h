#pragma once
// Discrete first-order and second-order (Butterworth, bilinear transform) low-pass filters for
// 1 kHz sensor streams (wrench, motor current). Spec is constant; Update() is allocation-free.

#include <Eigen/Core>

#include "core/status.h"

namespace omniumi::sensors {

// Second-order Butterworth low-pass on an N-vector, direct form II transposed.
template <int N>
class ButterworthLowPass {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  struct Spec {
    double cutoff_hz = 50.0;
    double sample_hz = 1000.0;
  };
  // Throws core::UserError when cutoff is not in (0, sample_hz / 2).
  explicit ButterworthLowPass(const Spec& spec);

  // Feeds one sample and returns the filtered value. A non-finite input is rejected: the last
  // output is returned and the status says why.
  core::Status Update(const Vec& x, Vec* y);
  void Reset(const Vec& x);

 private:
  double b0_ = 0, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;
  Vec z1_ = Vec::Zero(), z2_ = Vec::Zero(), last_ = Vec::Zero();
  bool primed_ = false;
};

extern template class ButterworthLowPass<1>;
extern template class ButterworthLowPass<3>;
extern template class ButterworthLowPass<6>;

}  // namespace omniumi::sensors
