#pragma once
// Distances between demonstration signals (omniumi demo-quality): dynamic time warping, which
// forgives a demonstration for being faster or slower than the reference but not for a
// different shape (overshoot, oscillation, a different level), and the time-aligned RMSE.
// MuJoCo-free; unit-tested.

#include <cstddef>
#include <vector>

namespace omniumi::demo {

// DTW with |a_i - b_j| as the local cost and the symmetric step pattern (match, insertion,
// deletion); returns the accumulated cost divided by the length of the warping path, i.e. the
// mean absolute difference along the best alignment (the signal's unit). `window` > 0 limits
// |i - j| (Sakoe-Chiba band, in samples, widened to cover a length difference); 0 = none.
// Empty inputs give 0 when both are empty, else infinity.
double Dtw(const std::vector<double>& a, const std::vector<double>& b, std::size_t window = 0);

// RMS of a_i - b_i over the common length (0 for empty inputs).
double Rmse(const std::vector<double>& a, const std::vector<double>& b);

// Force oscillation: RMS of the signal's deviation from its centred moving average of
// `window` samples, over samples [from, to).
double Oscillation(const std::vector<double>& x, std::size_t window, std::size_t from,
                   std::size_t to);

}  // namespace omniumi::demo
