#include "runtime/gripper_stack.h"

#include <gtest/gtest.h>

#include "runtime/fakes.h"

namespace omniumi::runtime {
namespace {

using testing::FakeGripper;

GripperStack::Spec Spec() {
  GripperStack::Spec s;
  s.controller.kp = 0.05;
  s.controller.kd = 0.0;
  s.width_open = 0.08;
  s.r_g = 0.0125;
  s.width_cycle_m = {0.08, 0.02};
  s.cycle_period_s = 1.0;
  s.monitor.width_per_rad = 0.0125;
  return s;
}

TEST(GripperStack, FollowsTheWidthCycleUntilAWidthIsCommanded) {
  FakeGripper g;
  g.state.width = 0.08;
  GripperStack stack(&g, Spec());
  Scheduler s(0.001);
  stack.Register(&s);
  s.Tick(0.0);
  EXPECT_EQ(g.writes, 1);
  EXPECT_NEAR(g.written.motor_current, 0.0, 1e-12);  // open, at the cycle's first width
  s.Tick(1.0);  // the cycle's second width: 0.06 m to close = 4.8 rad at the motor
  EXPECT_NEAR(g.written.motor_current, 0.05 * 4.8 / 0.2, 1e-9);
  stack.SetWidth(0.07);
  s.Tick(1.001);
  EXPECT_NEAR(g.written.motor_current, 0.05 * 0.8 / 0.2, 1e-9);
}

TEST(GripperStack, AnEncoderJumpIsNotUsedTheLastGoodReadingHolds) {
  FakeGripper g;
  g.state.motor_angle = 1.0;
  g.state.width = 0.08 - 0.0125;
  GripperStack stack(&g, Spec());
  Scheduler s(0.001);
  stack.Register(&s);
  s.Tick(0.0);
  s.Tick(0.001);
  EXPECT_DOUBLE_EQ(stack.state().motor_angle, 1.0);
  g.state.motor_angle = 3.0;  // 2 rad in 1 ms at zero velocity: a glitch
  g.state.width = 0.08 - 3.0 * 0.0125;
  s.Tick(0.002);
  EXPECT_DOUBLE_EQ(stack.state().motor_angle, 1.0);
}

}  // namespace
}  // namespace omniumi::runtime
