#include "hal/clock.h"

#include <gtest/gtest.h>

namespace omniumi::hal {
namespace {

TEST(SteadyClock, MonotonicFromZero) {
  SteadyClock c;
  const double a = c.Now();
  const double b = c.Now();
  EXPECT_GE(a, 0.0);
  EXPECT_GE(b, a);
  EXPECT_LT(a, 1.0);
}

}  // namespace
}  // namespace omniumi::hal
