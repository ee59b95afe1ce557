// The hub and the observation assembler: latency, newest-sample-wins under reordering, the
// freshness check that flags a stale modality, and the simulated hub's latency bursts.
#include "sensors/observation.h"

#include <gtest/gtest.h>

namespace omniumi::sensors {
namespace {

ObservationAssembler::Spec WrenchOnly(double latency, double max_age) {
  ObservationAssembler::Spec s;
  s.links[kWrench].latency_s = latency;
  s.max_age_s[kWrench] = max_age;
  return s;
}

core::Vector6d W(double v) { return core::Vector6d::Constant(v); }

TEST(ObservationAssembler, ASampleArrivesAfterItsLatencyWithItsAge) {
  ObservationAssembler a(WrenchOnly(0.005, 0.0), 1, 0);
  ObservationFrame f;
  a.PushWrench(0.0, W(1.0));
  a.Assemble(0.004, &f);
  EXPECT_FALSE(f.status[kWrench].valid);
  a.Assemble(0.005, &f);
  ASSERT_TRUE(f.status[kWrench].valid);
  EXPECT_EQ(f.wrench[0], 1.0);
  EXPECT_DOUBLE_EQ(f.status[kWrench].age, 0.005);
  EXPECT_EQ(f.status[kWrench].faults, kFaultNone);  // max_age 0: not checked
}

TEST(ObservationAssembler, UnderJitterTheNewestSampleWins) {
  ObservationAssembler::Spec s;
  s.links[kWrench] = {0.001, 0.02, 0.0};
  ObservationAssembler a(s, 3, 0);
  for (int k = 0; k < 50; ++k) a.PushWrench(1e-3 * k, W(k));
  ObservationFrame f;
  a.Assemble(1.0, &f);  // everything has arrived
  EXPECT_EQ(f.wrench[0], 49.0);
  EXPECT_EQ(f.status[kWrench].received, 50u);
}

TEST(ObservationAssembler, FlagsAModalityStaleOnceItsNewestSampleIsTooOld) {
  ObservationAssembler a(WrenchOnly(0.001, 0.006), 1, 0);
  ObservationFrame f;
  a.Assemble(0.0, &f);  // nothing yet: stale
  EXPECT_EQ(f.status[kWrench].faults, kFaultStale);
  for (int k = 0; k <= 100; ++k) a.PushWrench(1e-3 * k, W(k));
  a.Assemble(0.1015, &f);
  EXPECT_EQ(f.status[kWrench].faults, kFaultNone);
  // The device goes quiet: fresh until 6 ms after its last sample, then stale, holding it.
  a.Assemble(0.1059, &f);
  EXPECT_EQ(f.status[kWrench].faults, kFaultNone);
  a.Assemble(0.1061, &f);
  EXPECT_EQ(f.status[kWrench].faults, kFaultStale);
  EXPECT_EQ(f.wrench[0], 100.0);
  EXPECT_STREQ(DeviceFaultName(f.status[kWrench].faults), "stale");
}

TEST(ObservationAssembler, DroppedSamplesAreCountedAndLeaveTheModalityStale) {
  ObservationAssembler::Spec s = WrenchOnly(0.001, 0.006);
  s.links[kWrench].drop_probability = 0.5;
  ObservationAssembler a(s, 2, 0);
  for (int k = 0; k < 1000; ++k) a.PushWrench(1e-3 * k, W(k));
  ObservationFrame f;
  a.Assemble(1.0, &f);
  EXPECT_GT(f.status[kWrench].dropped, 400u);
  EXPECT_LT(f.status[kWrench].dropped, 600u);
  EXPECT_EQ(f.status[kWrench].received + f.status[kWrench].dropped, 1000u);
  s.links[kWrench].drop_probability = 1.0;  // nothing gets through
  ObservationAssembler none(s, 2, 0);
  for (int k = 0; k < 100; ++k) none.PushWrench(1e-3 * k, W(k));
  none.Assemble(0.1, &f);
  EXPECT_FALSE(f.status[kWrench].valid);
  EXPECT_EQ(f.status[kWrench].faults, kFaultStale);
}

TEST(HubBursts, DelayEverySampleSentDuringABurstAndAreSeeded) {
  const HubBurstSpec spec{2.0, 0.05, 0.04};
  HubBursts a(spec, 5, 0), b(spec, 5, 0), c(spec, 6, 0);
  int delayed = 0, differ = 0;
  for (int k = 0; k < 10000; ++k) {
    const double t = 1e-3 * k;
    const double d = a.Delay(t);
    EXPECT_TRUE(d == 0.0 || d == 0.04);
    delayed += d > 0.0;
    EXPECT_EQ(d, b.Delay(t));
    differ += d != c.Delay(t);
  }
  // 2 bursts/s of 50 ms over 10 s: ~20 bursts, ~10 % of the time (bursts never overlap).
  EXPECT_GT(a.bursts(), 8);
  EXPECT_LT(a.bursts(), 35);
  EXPECT_GT(delayed, 400);
  EXPECT_LT(delayed, 2000);
  EXPECT_GT(differ, 0);
  HubBursts off(HubBurstSpec{}, 5, 0);
  EXPECT_EQ(off.Delay(1.0), 0.0);
  EXPECT_EQ(off.bursts(), 0);
}

TEST(ObservationAssembler, ABurstMakesTheFrameOlderAndStale) {
  ObservationAssembler::Spec s = WrenchOnly(0.001, 0.006);
  s.bursts = {1000.0, 0.2, 0.05};  // a burst from the first sample on
  ObservationAssembler a(s, 1, 0);
  for (int k = 0; k <= 100; ++k) a.PushWrench(1e-3 * k, W(k));
  ObservationFrame f;
  a.Assemble(0.1005, &f);
  ASSERT_TRUE(f.status[kWrench].valid);
  EXPECT_NEAR(f.status[kWrench].age, 0.0515, 1e-9);  // the sample of t = 0.049 s
  EXPECT_EQ(f.status[kWrench].faults, kFaultStale);
  EXPECT_GE(a.bursts(), 1);
}

}  // namespace
}  // namespace omniumi::sensors
