// The gripper motor's health checks: a glitched encoder reading and a current spike are flagged
// and replaced by the last good reading; fast real motion and current noise are not flagged.
#include "sensors/gripper_monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/status.h"

namespace omniumi::sensors {
namespace {

hal::GripperState Reading(double t, double angle, double velocity = 0.0) {
  hal::GripperState s;
  s.stamp = t;
  s.motor_angle = angle;
  s.motor_velocity = velocity;
  s.width = 0.08 - 0.0125 * angle;
  return s;
}

TEST(GripperMonitor, PassesFastMotionAndFlagsAGlitchUntilItEnds) {
  GripperMonitor m(GripperMonitor::Spec{});
  hal::GripperState good;
  double angle = 0.0;
  // Closing at up to 100 rad/s, accelerating and stopping hard: never flagged.
  double v = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const double v_next = k < 100 ? 1.0 * k : (k < 110 ? 100.0 - 10.0 * (k - 100) : 0.0);
    angle += 0.5 * (v + v_next) * 1e-3;
    v = v_next;
    ASSERT_EQ(m.CheckEncoder(Reading(1e-3 * k, angle, v), &good), kFaultNone) << k;
    EXPECT_EQ(good.motor_angle, angle);
  }
  const double before = angle;
  // A glitch of one radian for 30 ms while the motor stands: each reading flagged, the last
  // good one kept with the new stamp.
  for (int k = 201; k < 231; ++k) {
    EXPECT_EQ(m.CheckEncoder(Reading(1e-3 * k, before + 1.0), &good), kFaultJump) << k;
    EXPECT_EQ(good.motor_angle, before);
    EXPECT_DOUBLE_EQ(good.stamp, 1e-3 * k);
  }
  // Back within reach: used again.
  EXPECT_EQ(m.CheckEncoder(Reading(0.231, before + 0.01), &good), kFaultNone);
  EXPECT_EQ(good.motor_angle, before + 0.01);
  EXPECT_EQ(m.seen(), kFaultJump);
}

TEST(GripperMonitor, AGlitchWhileTheMotorMovesIsJudgedAgainstTheVelocity) {
  GripperMonitor m(GripperMonitor::Spec{});
  hal::GripperState good;
  double angle = 0.0;
  for (int k = 0; k <= 50; ++k) {  // 40 rad/s
    ASSERT_EQ(m.CheckEncoder(Reading(1e-3 * k, angle, 40.0), &good), kFaultNone);
    angle += 0.04;
  }
  // 20 ms of glitch (-1 rad) while it keeps turning: flagged although 40 rad/s x 20 ms is
  // within a speed bound's reach of the last good reading.
  for (int k = 51; k < 71; ++k) {
    EXPECT_EQ(m.CheckEncoder(Reading(1e-3 * k, angle - 1.0, 40.0), &good), kFaultJump) << k;
    // Dead reckoning: the passed-on reading follows the motor, not the glitch.
    EXPECT_NEAR(good.motor_angle, angle, 1e-9) << k;
    EXPECT_NEAR(good.width, 0.08 - 0.0125 * angle, 1e-9) << k;
    angle += 0.04;
  }
  EXPECT_EQ(m.CheckEncoder(Reading(0.071, angle, 40.0), &good), kFaultNone);
}

TEST(GripperMonitor, AnOffsetThatStaysIsAcceptedOnceTheDriftAllowanceCoversIt) {
  GripperMonitor m(GripperMonitor::Spec{});  // 0.1 rad + 1 rad/s
  hal::GripperState good;
  ASSERT_EQ(m.CheckEncoder(Reading(0.0, 0.0), &good), kFaultNone);
  EXPECT_EQ(m.CheckEncoder(Reading(0.001, 0.5), &good), kFaultJump);  // 0.101 rad of reach
  EXPECT_EQ(m.CheckEncoder(Reading(0.3, 0.5), &good), kFaultJump);    // 0.4
  EXPECT_EQ(m.CheckEncoder(Reading(0.41, 0.5), &good), kFaultNone);   // 0.51
}

TEST(GripperMonitor, NonFiniteReadingsAreNeverPassedOn) {
  GripperMonitor m(GripperMonitor::Spec{});
  hal::GripperState good;
  ASSERT_EQ(m.CheckEncoder(Reading(0.0, 0.3), &good), kFaultNone);
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    hal::GripperState r = Reading(0.001, 0.3);
    r.width = bad;
    EXPECT_EQ(m.CheckEncoder(r, &good), kFaultNonFinite);
    EXPECT_TRUE(std::isfinite(good.width));
    r = Reading(0.001, bad);
    EXPECT_EQ(m.CheckEncoder(r, &good), kFaultNonFinite);
    EXPECT_EQ(good.motor_angle, 0.3);
    double i = 0.0;
    EXPECT_EQ(m.CheckCurrent(bad, 1.0, &i), kFaultNonFinite);
    EXPECT_TRUE(std::isfinite(i));
  }
  EXPECT_EQ(m.seen(), kFaultNonFinite);
}

TEST(GripperMonitor, ACurrentOffItsCommandIsASpikeAndNoiseIsNot) {
  GripperMonitor m(GripperMonitor::Spec{});
  std::mt19937_64 gen(7);
  std::normal_distribution<double> noise(0.0, 0.012);  // the profile's noise, +20 %
  double i = 0.0;
  // The command swings across the driver's whole range; the reading follows it.
  for (int k = 0; k < 10000; ++k) {
    const double cmd = 2.5 * std::sin(0.01 * k);
    ASSERT_EQ(m.CheckCurrent(cmd + noise(gen), cmd, &i), kFaultNone) << k;
  }
  const double last = i;
  EXPECT_EQ(m.CheckCurrent(1.0 + 2.0, 1.0, &i), kFaultSpike);
  EXPECT_EQ(i, last);  // the last good reading holds
  EXPECT_EQ(m.CheckCurrent(1.0 - 0.6, 1.0, &i), kFaultSpike);
  EXPECT_EQ(m.CheckCurrent(1.01, 1.0, &i), kFaultNone);
  EXPECT_EQ(i, 1.01);
  EXPECT_EQ(m.seen(), kFaultSpike);
  EXPECT_STREQ(DeviceFaultName(m.seen()), "spike");
}

TEST(GripperMonitor, RejectsASpecThatCannotWork) {
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    GripperMonitor::Spec s;
    s.jump_margin_rad = bad;
    EXPECT_THROW(GripperMonitor{s}, core::UserError);
    s = {};
    s.spike_current_A = bad;
    EXPECT_THROW(GripperMonitor{s}, core::UserError);
    if (bad < 0.0 || !std::isfinite(bad)) {
      s = {};
      s.drift_rad_per_s = bad;
      EXPECT_THROW(GripperMonitor{s}, core::UserError);
    }
  }
}

}  // namespace
}  // namespace omniumi::sensors
