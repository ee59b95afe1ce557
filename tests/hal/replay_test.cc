// The replay drivers: the latest sample at or before t, whatever order Read is called in.
#include "hal/replay.h"

#include <gtest/gtest.h>

#include "core/rng.h"

namespace omniumi::hal {
namespace {

DeviceLog Log() {
  DeviceLog log;
  for (int i = 0; i < 5; ++i) {
    WrenchSample w;
    w.stamp = 0.1 * i;
    w.w[2] = i;
    log.ft.push_back(w);
    PoseSample p;
    p.stamp = w.stamp;
    p.valid = true;
    p.pose.translation().x() = i;
    log.ft_pose.push_back(p);
    GripperState g;
    g.stamp = w.stamp;
    g.motor_current = 10.0 * i;
    log.gripper.push_back(g);
  }
  return log;
}

TEST(Replay, LatestSampleAtOrBefore) {
  const DeviceLog log = Log();
  ReplayForceTorqueSensor ft(log.ft);
  WrenchSample w;
  EXPECT_FALSE(ft.Read(-0.01, &w).ok());
  ASSERT_TRUE(ft.Read(0.0, &w).ok());
  EXPECT_EQ(w.w[2], 0.0);
  ASSERT_TRUE(ft.Read(0.25, &w).ok());
  EXPECT_EQ(w.w[2], 2.0);
  ASSERT_TRUE(ft.Read(9.0, &w).ok());
  EXPECT_EQ(w.w[2], 4.0);
  ASSERT_TRUE(ft.Read(0.15, &w).ok());  // back in time: searched again
  EXPECT_EQ(w.w[2], 1.0);
}

TEST(Replay, ReadsInAnyOrderMatchASearchOfTheWholeLog) {
  DeviceLog log;
  for (int i = 0; i < 30000; ++i) {
    WrenchSample w;
    w.stamp = 1e-3 * (i / 3);  // runs of equal stamps: the last of a run is the latest
    w.w[0] = i;
    log.ft.push_back(w);
  }
  ReplayForceTorqueSensor ft(log.ft);
  core::Rng rng(5);
  for (int k = 0; k < 3000; ++k) {
    // Mostly forward in small steps, sometimes a jump either way.
    const double t = k % 10 == 0 ? rng.Uniform(-0.01, 11.0) : 1e-3 * (k % 997) * 3;
    long want = -1;
    for (std::size_t i = 0; i < log.ft.size() && log.ft[i].stamp <= t; ++i)
      want = static_cast<long>(i);
    WrenchSample w;
    const bool ok = ft.Read(t, &w).ok();
    ASSERT_EQ(ok, want >= 0) << t;
    if (ok) {
      ASSERT_EQ(w.w[0], static_cast<double>(want)) << t;
    }
  }
}

TEST(Replay, PoseAndGripper) {
  const DeviceLog log = Log();
  ReplayPoseTracker pose(log.ft_pose);
  ReplayGripper gripper(log.gripper);
  PoseSample p;
  GripperState g;
  ASSERT_TRUE(pose.Read(0.31, &p).ok());
  EXPECT_EQ(p.pose.translation().x(), 3.0);
  ASSERT_TRUE(gripper.Read(0.4, &g).ok());
  EXPECT_EQ(g.motor_current, 40.0);
  EXPECT_TRUE(gripper.Write(0.4, GripperCommand{}).ok());
  const DeviceLog empty;
  ReplayGripper none(empty.gripper);
  EXPECT_EQ(none.Read(1.0, &g).code(), core::StatusCode::kUnavailable);
}

}  // namespace
}  // namespace omniumi::hal
