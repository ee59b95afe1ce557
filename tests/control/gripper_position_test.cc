#include "control/gripper_position.h"

#include <gtest/gtest.h>

#include <limits>

namespace omniumi::control {
namespace {

TEST(GripperPosition, PdOnMotorAngleInAmpere) {
  GripperPositionController c({0.5, 0.02, 0.2, 2.5});
  c.SetTarget(1.0);
  hal::GripperState s;
  s.motor_angle = 0.8;
  s.motor_velocity = 1.0;
  hal::GripperCommand cmd;
  ASSERT_TRUE(c.Update(0.0, s, &cmd).ok());
  EXPECT_NEAR(cmd.motor_current, (0.5 * 0.2 - 0.02 * 1.0) / 0.2, 1e-12);
}

TEST(GripperPosition, CurrentLimitAndNaN) {
  GripperPositionController c({0.5, 0.02, 0.2, 2.5});
  c.SetTarget(100.0);
  hal::GripperState s;
  hal::GripperCommand cmd;
  ASSERT_TRUE(c.Update(0.0, s, &cmd).ok());
  EXPECT_DOUBLE_EQ(cmd.motor_current, 2.5);
  s.motor_angle = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(c.Update(0.001, s, &cmd).ok());
  EXPECT_TRUE(c.faulted());
  EXPECT_DOUBLE_EQ(cmd.motor_current, 2.5);
  EXPECT_THROW(GripperPositionController({0.5, 0.02, 0.0, 2.5}), core::UserError);
}

}  // namespace
}  // namespace omniumi::control
