// GraspTracker on constructed tick sequences: establishment, slip, a tick's contact dropout, a
// set-down and a loss.
#include "tasks/metrics.h"

#include <gtest/gtest.h>

namespace omniumi::tasks {
namespace {

using Tick = GraspTracker::Tick;

// Feeds ticks at 1 kHz from t0 to t1 with the given contacts and axial position function.
template <typename F>
double Feed(GraspTracker& g, double t0, double t1, bool left, bool right, F axial, bool zone) {
  double t = t0;
  for (; t < t1 - 1e-9; t += 0.001) g.Update(Tick{t, left, right, axial(t), zone});
  return t;
}

TEST(GraspTracker, HeldLiftedAndSetDownIsNoSlip) {
  GraspTracker g;
  double t = Feed(
      g, 0.0, 0.2, true, false, [](double) { return 0.0; }, false);  // one pad
  EXPECT_FALSE(g.established());
  t = Feed(
      g, t, 1.0, true, true, [](double) { return 0.01; }, false);
  EXPECT_TRUE(g.established());
  t = Feed(
      g, t, 3.0, true, true, [](double) { return 0.0105; }, false);  // 0.5 mm lag
  t = Feed(
      g, t, 3.2, false, false, [](double) { return 0.0105; }, true);  // let go in the tray
  EXPECT_TRUE(g.ended());
  EXPECT_FALSE(g.lost());
  EXPECT_NEAR(g.slip(), 0.0005, 1e-9);
}

TEST(GraspTracker, AxialCreepIsSlip) {
  GraspTracker g;
  double t = Feed(
      g, 0.0, 0.5, true, true, [](double) { return 0.0; }, false);
  t = Feed(
      g, t, 1.5, true, true, [t](double s) { return 0.02 * (s - t); }, false);  // 2 cm/s
  EXPECT_NEAR(g.slip(), 0.02, 1e-3);
  EXPECT_FALSE(g.ended());
}

TEST(GraspTracker, AOneTickDropoutIsNotARelease) {
  GraspTracker g;
  double t = Feed(
      g, 0.0, 0.5, true, true, [](double) { return 0.0; }, false);
  t = Feed(
      g, t, 0.52, false, false, [](double) { return 0.0; }, false);  // 20 ms without contact
  t = Feed(
      g, t, 1.0, true, true, [](double) { return 0.0; }, false);
  EXPECT_FALSE(g.ended());
  EXPECT_FALSE(g.lost());
}

TEST(GraspTracker, LettingGoOutsideTheZoneIsALoss) {
  GraspTracker g;
  double t = Feed(
      g, 0.0, 0.5, true, true, [](double) { return 0.0; }, false);
  t = Feed(
      g, t, 0.7, false, false, [](double) { return 0.0; }, false);
  EXPECT_TRUE(g.ended());
  EXPECT_TRUE(g.lost());
  EXPECT_NEAR(g.ended_at(), 0.5, 1e-6);
}

TEST(GraspTracker, ContactsBeforeEstablishmentDoNotCount) {
  GraspTracker g;
  double t = 0.0;
  for (int k = 0; k < 10; ++k) {  // pads bouncing on and off every 0.1 s
    t = Feed(
        g, t, t + 0.1, true, true, [](double) { return 0.0; }, false);
    t = Feed(
        g, t, t + 0.1, false, false, [](double) { return 0.05; }, false);
  }
  EXPECT_FALSE(g.established());
  EXPECT_FALSE(g.ended());
  EXPECT_EQ(g.slip(), 0.0);
}

}  // namespace
}  // namespace omniumi::tasks

namespace omniumi::tasks {
namespace {

TEST(CupOutcome, ClassifiesTheThreeOutcomesOnConstructedDrops) {
  EXPECT_STREQ(ClassifyCupRelease(-0.30, 0.0, 0.05).outcome, "selective_release");
  EXPECT_TRUE(ClassifyCupRelease(-0.30, -0.001, 0.05).success);
  EXPECT_STREQ(ClassifyCupRelease(-0.01, 0.0, 0.05).outcome, "both_retained");  // sagged, held
  EXPECT_STREQ(ClassifyCupRelease(-0.30, -0.30, 0.05).outcome, "both_dropped");
  EXPECT_FALSE(ClassifyCupRelease(-0.30, -0.30, 0.05).success);
  EXPECT_STREQ(ClassifyCupRelease(0.0, -0.30, 0.05).outcome, "both_dropped");
}

}  // namespace
}  // namespace omniumi::tasks
