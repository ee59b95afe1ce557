// DTW, RMSE and the oscillation measure of the demonstration-quality study.
#include "demo/signal_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace omniumi::demo {
namespace {

std::vector<double> Pulse(std::size_t n, std::size_t at, std::size_t width, double height) {
  std::vector<double> x(n, 0.0);
  for (std::size_t i = at; i < at + width && i < n; ++i) x[i] = height;
  return x;
}

TEST(SignalDistance, DtwForgivesTimingButNotShape) {
  const auto ref = Pulse(200, 50, 40, 8.0);
  EXPECT_EQ(Dtw(ref, ref), 0.0);
  const auto late = Pulse(200, 60, 40, 8.0);  // the same pulse 10 samples later
  EXPECT_LT(Dtw(ref, late), 0.05);
  EXPECT_GT(Rmse(ref, late), 2.0);                       // RMSE punishes the shift
  const auto harder = Pulse(200, 50, 40, 24.0);          // 3x the force
  EXPECT_NEAR(Dtw(ref, harder), 16.0 * 40 / 200, 1e-9);  // 16 N more over 40 of 200 samples
  // Symmetric, and different lengths are fine.
  EXPECT_DOUBLE_EQ(Dtw(ref, harder), Dtw(harder, ref));
  EXPECT_LT(Dtw(ref, Pulse(180, 45, 36, 8.0)), 0.1);
  // A band narrower than the shift cannot align it.
  EXPECT_GT(Dtw(ref, Pulse(200, 90, 40, 8.0), 5), Dtw(ref, Pulse(200, 90, 40, 8.0)));
  EXPECT_EQ(Dtw({}, {}), 0.0);
  EXPECT_EQ(Dtw({1.0}, {}), std::numeric_limits<double>::infinity());
}

TEST(SignalDistance, RmseAndOscillation) {
  EXPECT_DOUBLE_EQ(Rmse({1, 2, 3}, {1, 2, 5}), std::sqrt(4.0 / 3.0));
  std::vector<double> steady(300, 5.0), wobbly(300);
  for (std::size_t i = 0; i < wobbly.size(); ++i) wobbly[i] = 5.0 + (i % 10 < 5 ? 1.0 : -1.0);
  EXPECT_EQ(Oscillation(steady, 50, 0, 300), 0.0);
  EXPECT_NEAR(Oscillation(wobbly, 50, 50, 250), 1.0, 0.05);
  EXPECT_EQ(Oscillation(wobbly, 50, 300, 400), 0.0);  // empty range
}

}  // namespace
}  // namespace omniumi::demo
