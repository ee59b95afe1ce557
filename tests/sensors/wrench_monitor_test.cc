// The F/T health monitor: a live, noisy stream with contact ramps raises nothing; each fault of a
// failing transducer or hub (dropout, NaN/Inf, saturation, a stuck reading, a bias jump) is
// flagged on the reading where it shows and counted in the episode's record.
#include "sensors/wrench_monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/rng.h"
#include "core/status.h"

namespace omniumi::sensors {
namespace {

constexpr double kDt = 0.001;

WrenchMonitor::Spec FtSpec() {
  WrenchMonitor::Spec s;
  s.range << 200, 200, 500, 10, 10, 10;  // an ATI Mini45-class transducer
  return s;
}

// Reading k of a live stream: 0.05 N / 0.002 N m noise, a 30 N press ramped over 60 ms.
Vector6d Live(core::Rng& rng, int k) {
  Vector6d w;
  const double press = 30.0 * std::clamp((k - 200) / 60.0, 0.0, 1.0);
  for (int i = 0; i < 3; ++i) w[i] = rng.Normal(0.0, 0.05);
  for (int i = 3; i < 6; ++i) w[i] = rng.Normal(0.0, 0.002);
  w[2] += press;
  return w;
}

TEST(WrenchMonitor, ALiveStreamWithContactRaisesNothing) {
  WrenchMonitor m(FtSpec());
  core::Rng rng(3);
  for (int k = 0; k < 2000; ++k) {
    std::uint32_t f = 1;
    EXPECT_TRUE(m.Check(k * kDt, k * kDt, Live(rng, k), &f).ok()) << k;
    EXPECT_EQ(f, kFaultNone);
  }
  EXPECT_EQ(m.seen(), kFaultNone);
  EXPECT_EQ(m.faulty_readings(), 0);
}

// Runs 100 live readings, then `bad` from reading 100 on (it returns the reading for k and may
// change the stamp); returns the faults of the first bad reading flagged and where.
struct Flag {
  std::uint32_t faults = 0;
  int at = -1;
};
template <typename Bad>
Flag FirstFlag(Bad bad, int readings = 300) {
  WrenchMonitor m(FtSpec());
  core::Rng rng(5);
  for (int k = 0; k < readings; ++k) {
    double stamp = k * kDt;
    Vector6d w = Live(rng, k);
    if (k >= 100) bad(k, &stamp, &w);
    std::uint32_t f = 0;
    const core::Status s = m.Check(k * kDt, stamp, w, &f);
    EXPECT_EQ(s.ok(), f == kFaultNone);
    if (f != kFaultNone) {
      EXPECT_EQ(s.code(), core::StatusCode::kFault);
      EXPECT_STREQ(s.message(), DeviceFaultName(f));
      EXPECT_EQ(m.seen() & f, f);
      return {f, k};
    }
  }
  return {};
}

TEST(WrenchMonitor, DropoutIsStaleOnceItOutlastsFivePeriods) {
  // The driver repeats its last packet (same stamp, same values) from reading 100 on.
  Vector6d held;
  const Flag f = FirstFlag([&](int k, double* stamp, Vector6d* w) {
    if (k == 100) held = *w;
    *stamp = 0.1;
    *w = held;
  });
  EXPECT_EQ(f.faults, kFaultStale);
  EXPECT_EQ(f.at, 106);  // 0.006 s after the last new reading > 0.005 s
}

TEST(WrenchMonitor, NanAndInfinityAreNonFiniteAtOnce) {
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const Flag f = FirstFlag([&](int k, double*, Vector6d* w) {
      if (k == 150) (*w)[4] = bad;
    });
    EXPECT_EQ(f.faults, kFaultNonFinite);
    EXPECT_EQ(f.at, 150);
  }
}

TEST(WrenchMonitor, AnAxisAtItsRatedRangeIsSaturated) {
  const Flag f = FirstFlag([](int k, double*, Vector6d* w) {
    if (k >= 120) (*w)[3] = 10.0;  // clipped at the rated 10 N m
  });
  EXPECT_EQ(f.faults & kFaultSaturated, kFaultSaturated);
  EXPECT_EQ(f.at, 120);
}

TEST(WrenchMonitor, ABitIdenticalReadingForFiftySamplesIsStuck) {
  // Stamps go on advancing (the hub is alive), the transducer's values freeze.
  Vector6d frozen;
  const Flag f = FirstFlag([&](int k, double*, Vector6d* w) {
    if (k == 100) frozen = *w;
    *w = frozen;
  });
  EXPECT_EQ(f.faults, kFaultStuck);
  EXPECT_EQ(f.at, 149);  // the 50th identical reading
}

TEST(WrenchMonitor, ABiasJumpIsFlaggedOnceWhenItsNewLevelStays) {
  WrenchMonitor m(FtSpec());
  core::Rng rng(9);
  int flagged = 0, first = -1;
  for (int k = 0; k < 400; ++k) {
    Vector6d w = Live(rng, k);
    if (k >= 300) w[0] += 80.0;  // the bias steps by 80 N and stays there
    std::uint32_t f = 0;
    (void)m.Check(k * kDt, k * kDt, w, &f);
    if (f != kFaultNone) {
      EXPECT_EQ(f, kFaultJump);
      if (first < 0) first = k;
      ++flagged;
    }
  }
  EXPECT_EQ(first, 319);  // confirmed by the 20th reading at the new level
  EXPECT_EQ(flagged, 1);
  EXPECT_EQ(m.seen(), kFaultJump);
  EXPECT_EQ(m.faulty_readings(), 1);
}

TEST(WrenchMonitor, AnImpactSpikeThatComesBackIsNoJump) {
  // 70 N for 3 ms, as MuJoCo's rigid contacts give when the bottle meets the table.
  const Flag f = FirstFlag([](int k, double*, Vector6d* w) {
    if (k >= 150 && k < 153) (*w)[2] += 70.0;
  });
  EXPECT_EQ(f.faults, kFaultNone);
  EXPECT_EQ(f.at, -1);
}

TEST(WrenchMonitor, ContactChatterAroundALevelIsNoJump) {
  // Alternating +-35 N spikes for 12 ms (seed 1004 of the bottle task shows such bursts when the
  // bottle meets the table): steps over the threshold, no shift of the level.
  const Flag f = FirstFlag([](int k, double*, Vector6d* w) {
    if (k >= 150 && k < 162) (*w)[2] += (k % 2 ? 35.0 : -35.0);
  });
  EXPECT_EQ(f.faults, kFaultNone);
}

TEST(WrenchMonitor, RefusesASpecThatCannotWork) {
  WrenchMonitor::Spec s = FtSpec();
  s.stale_after_s = 0.0;
  EXPECT_THROW(WrenchMonitor{s}, core::UserError);
  s = FtSpec();
  s.stuck_samples = 1;
  EXPECT_THROW(WrenchMonitor{s}, core::UserError);
  s = FtSpec();
  s.range[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(WrenchMonitor{s}, core::UserError);
  s = FtSpec();
  s.jump_force = -1.0;
  EXPECT_THROW(WrenchMonitor{s}, core::UserError);
}

}  // namespace
}  // namespace omniumi::sensors
