#include "sim/step_rate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/mujoco_test.h"
#include "sim/scene.h"

namespace omniumi::sim {
namespace {

class StepRateTest : public testing::MujocoTest {};

// 0.3 s of the twin at 1 kHz: snapshots at ticks 0, 100 and 200, each stepped 0.1 s raw; the
// twin timed over its 300 ticks after the warm-up. Both rates come out finite and positive.
TEST_F(StepRateTest, TimesTheTwinAndRawSteppingOverTheSameStates) {
  const StepRates r = MeasureStepRates(ResolveScene("handheld_free"), 0.3);
  EXPECT_EQ(r.twin_ticks, 300);
  EXPECT_EQ(r.raw_steps, 300);
  EXPECT_TRUE(std::isfinite(r.raw) && r.raw > 0.0) << r.raw;
  EXPECT_TRUE(std::isfinite(r.twin) && r.twin > 0.0) << r.twin;
}

}  // namespace
}  // namespace omniumi::sim
