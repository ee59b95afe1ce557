#include "sensors/low_pass_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace omniumi::sensors {
namespace {

using Filter = ButterworthLowPass<1>;

double Amplitude(double freq_hz) {
  Filter f({50.0, 1000.0});
  Filter::Vec y;
  double peak = 0.0;
  for (int i = 0; i < 4000; ++i) {
    const double x = std::sin(2 * std::numbers::pi * freq_hz * i / 1000.0);
    (void)f.Update(Filter::Vec::Constant(x), &y);
    if (i > 2000) peak = std::max(peak, std::abs(y[0]));
  }
  return peak;
}

TEST(ButterworthLowPass, UnitDcGainAndCutoffAtMinus3dB) {
  EXPECT_NEAR(Amplitude(1.0), 1.0, 1e-3);
  EXPECT_NEAR(Amplitude(50.0), 1.0 / std::sqrt(2.0), 0.01);
  EXPECT_LT(Amplitude(400.0), 0.03);
}

TEST(ButterworthLowPass, StartsAtFirstSampleWithoutTransient) {
  ButterworthLowPass<3> f({20.0, 1000.0});
  ButterworthLowPass<3>::Vec y;
  const Eigen::Vector3d x(1, -2, 3);
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(f.Update(x, &y).ok());
    EXPECT_TRUE(y.isApprox(x, 1e-12));
  }
}

TEST(ButterworthLowPass, RejectsNonFiniteAndHoldsLastOutput) {
  Filter f({50.0, 1000.0});
  Filter::Vec y;
  ASSERT_TRUE(f.Update(Filter::Vec::Constant(2.0), &y).ok());
  const auto s = f.Update(Filter::Vec::Constant(std::numeric_limits<double>::quiet_NaN()), &y);
  EXPECT_FALSE(s.ok());
  EXPECT_DOUBLE_EQ(y[0], 2.0);
}

TEST(ButterworthLowPass, InvalidCutoffIsAUserError) {
  EXPECT_THROW(Filter({600.0, 1000.0}), core::UserError);
  EXPECT_THROW(Filter({0.0, 1000.0}), core::UserError);
}

}  // namespace
}  // namespace omniumi::sensors
