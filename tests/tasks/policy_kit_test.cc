// The reference policies' shared kit, without a scene.
#include "tasks/policy_kit.h"

#include <gtest/gtest.h>

namespace omniumi::tasks::kit {
namespace {

TEST(WaypointFollower, MovesAtMostOneStepAPeriodAndLandsOnTheGoal) {
  WaypointFollower move(kSpeed, kDt);  // 12 mm a period
  move.Start({0, 0, 0});
  EXPECT_FALSE(move.Toward({0.03, 0, 0}));
  EXPECT_NEAR(move.command().x(), 0.012, 1e-15);
  EXPECT_FALSE(move.Toward({0.03, 0, 0}, 0.5));  // at half speed
  EXPECT_NEAR(move.command().x(), 0.018, 1e-15);
  EXPECT_TRUE(move.Toward({0.03, 0, 0}));
  EXPECT_EQ(move.command(), Eigen::Vector3d(0.03, 0, 0));
}

TEST(ActionAt, CarriesTheBasePositionInTheStartFrame) {
  TaskObservation o;
  o.T_base_start.translation() = Eigen::Vector3d(0.4, 0.1, 0.3);
  o.T_base_start.linear() = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()).matrix();
  const Action a = ActionAt(o, {0.4, 0.2, 0.3}, 0.05, {1, 2, 3});
  EXPECT_NEAR((a.d - Eigen::Vector3d(0.1, 0, 0)).norm(), 0.0, 1e-12);  // base +y is start +x
  EXPECT_DOUBLE_EQ(a.w_g, 0.05);
  EXPECT_EQ(a.f, Eigen::Vector3d(1, 2, 3));
}

TEST(PhaseClock, CountsTicksAndSettledPeriodsPerPhaseAndTimesOutNearness) {
  enum class P { kA, kB };
  PhaseClock<P> clock(P::kA);
  Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d far(0.1, 0, 0);
  EXPECT_TRUE(clock.Near(T_base_tcp, {0.005, 0, 0}));
  for (int k = 0; k < 40; ++k) clock.Tick();
  clock.Settle();
  EXPECT_FALSE(clock.Near(T_base_tcp, far));
  clock.Tick();  // 41 periods: move on wherever it is
  EXPECT_TRUE(clock.Near(T_base_tcp, far));
  EXPECT_EQ(clock.stable(), 1);
  clock.Next(P::kB);
  EXPECT_EQ(clock.phase(), P::kB);
  EXPECT_EQ(clock.ticks(), 0);
  EXPECT_EQ(clock.stable(), 0);
  clock.Tick();
  clock.Reset(P::kA);
  EXPECT_EQ(clock.phase(), P::kA);
  EXPECT_EQ(clock.ticks(), 0);
}

TEST(MoveTo, ArrivesWhenTheCommandIsThereAndTheTcpNear) {
  enum class P { kA };
  PhaseClock<P> clock(P::kA);
  WaypointFollower move(kSpeed, kDt);
  move.Start({0, 0, 0});
  const Eigen::Vector3d goal(0.01, 0, 0);
  Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();
  T_base_tcp.translation() = Eigen::Vector3d(-0.01, 0, 0);  // lagging 2 cm behind
  EXPECT_FALSE(MoveTo(&move, clock, T_base_tcp, goal));
  EXPECT_EQ(move.command(), goal);  // the command got there in one period
  T_base_tcp.translation() = Eigen::Vector3d(0.008, 0, 0);
  EXPECT_TRUE(MoveTo(&move, clock, T_base_tcp, goal));
}

TEST(CloseToForce, ClosesUntilContactThenSettlesOnTheTarget) {
  enum class P { kClose };
  PhaseClock<P> clock(P::kClose);
  double width = 0.05;
  bool contact = false;
  EXPECT_FALSE(CloseToForce(0.5, 10.0, 1.0, &width, &contact, &clock));
  EXPECT_DOUBLE_EQ(width, 0.046);  // 4 mm a period in the air
  EXPECT_FALSE(contact);
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(CloseToForce(9.5, 10.0, 1.0, &width, &contact, &clock));
  EXPECT_TRUE(contact);
  EXPECT_TRUE(CloseToForce(10.2, 10.0, 1.0, &width, &contact, &clock));  // the 5th settled period
  EXPECT_DOUBLE_EQ(width, 0.046 - 4 * 5e-5 + 2e-5);
  // A force that falls after contact is regulated (1e-4 m/N), not closed on 4 mm again.
  const double before = width;
  CloseToForce(0.2, 10.0, 1.0, &width, &contact, &clock);
  EXPECT_DOUBLE_EQ(width, before - 9.8e-4);
}

TEST(RegulateWidth, ClosesOnTooLittleForceAndOpensOnTooMuch) {
  EXPECT_DOUBLE_EQ(RegulateWidth(0.05, 10.0, 4.0), 0.05 - 6e-4);
  EXPECT_DOUBLE_EQ(RegulateWidth(0.05, 10.0, 13.0), 0.05 + 3e-4);
  EXPECT_DOUBLE_EQ(RegulateWidth(0.05, 10.0, 10.0), 0.05);
}

}  // namespace
}  // namespace omniumi::tasks::kit
