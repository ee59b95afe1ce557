#include "runtime/arm_stack.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "control/kinematics.h"
#include "runtime/fakes.h"

namespace omniumi::runtime {
namespace {

using ::testing::_;
using testing::FakeFt;
using testing::MockArm;
using ::testing::NiceMock;

const std::string kArmUrdf = std::string(OMNIUMI_SOURCE_DIR) + "/models/arm/fr3.urdf";

class Arm : public ::testing::Test {
 protected:
  Arm() : robot_(control::RobotModel::FromUrdfFile(kArmUrdf, "fr3_link0", "fr3_link8")) {
    home_.resize(7);
    home_ << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
    spec_.home = home_;
    spec_.joint.stiffness = Eigen::VectorXd::Constant(7, 100.0);
    spec_.joint.damping = Eigen::VectorXd::Constant(7, 10.0);
    spec_.joint.tau_rate_limit = 0.0;
    spec_.execution.hybrid.rot_stiffness = Eigen::Vector3d::Constant(50.0);
    spec_.execution.hybrid.joint_damping = Eigen::VectorXd::Constant(7, 2.0);
    spec_.execution.cartesian.rot_stiffness = Eigen::Vector3d::Constant(50.0);
    spec_.tool.translation() = Eigen::Vector3d(0.0, 0.0, 0.1);
    testing::HoldAt(&arm_, &q_);  // the arm holds still at q_ (set by each test)
    q_ = home_;
  }
  control::RobotModel robot_;
  Eigen::VectorXd home_, q_;
  ArmStack::Spec spec_;
  NiceMock<MockArm> arm_;
};

TEST_F(Arm, JointImpedanceHoldsHomeWritingGravityTorquesEveryTick) {
  ArmStack stack(&arm_, &robot_, spec_);
  Scheduler s(0.001);
  stack.Register(&s);
  EXPECT_CALL(arm_, Write(_, _)).Times(11);
  for (int k = 0; k < 10; ++k) s.Tick(0.001 * k);
  control::KinematicsData kin(robot_);
  EXPECT_TRUE(stack.command().tau.isApprox(control::GravityTorques(robot_, kin, home_), 1e-12));
  EXPECT_FALSE(stack.cartesian());
  EXPECT_FALSE(stack.TcpPose().has_value());
  EXPECT_THROW((void)stack.SetTarget(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Ones()),
               std::logic_error);
  // Away from home the spring pulls back: joint 1 is 0.1 rad past home.
  q_[0] += 0.1;
  s.Tick(0.01);
  const Eigen::VectorXd g = control::GravityTorques(robot_, kin, q_);
  EXPECT_NEAR(stack.command().tau[0] - g[0], -10.0, 1e-9);
}

TEST_F(Arm, ACartesianPathAppendsTheToolAndStartsAtHome) {
  spec_.controller = "hybrid";
  ArmStack stack(&arm_, &robot_, spec_);
  Scheduler s(0.001);
  stack.Register(&s);
  for (int k = 0; k < 5; ++k) s.Tick(0.001 * k);
  ASSERT_TRUE(stack.cartesian());
  const control::RobotModel bare =
      control::RobotModel::FromUrdfFile(kArmUrdf, "fr3_link0", "fr3_link8");
  control::KinematicsData kin(bare);
  control::ForwardKinematics(bare, kin, home_);
  const Eigen::Isometry3d expected = kin.tip_pose * spec_.tool;
  EXPECT_TRUE(stack.TcpPose()->isApprox(expected, 1e-12));
  // At its home target the hybrid path commands gravity only (within the damping of qd = 0).
  control::KinematicsData kin_tool(robot_);
  EXPECT_TRUE(stack.command().tau.isApprox(control::GravityTorques(robot_, kin_tool, home_), 1e-6));
}

TEST_F(Arm, AdmittanceTaresTheForceSensorOnItsFirstTicks) {
  spec_.controller = "admittance";
  FakeFt ft;
  ft.w.head<3>() = Eigen::Vector3d(0.0, 0.0, -4.0);  // the tool's weight
  ArmStack::FtInput input;
  input.sensor = &ft;
  input.mount.T_tip_frame.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).matrix();
  ArmStack stack(&arm_, &robot_, spec_, &input);
  Scheduler s(0.001);
  stack.Register(&s);
  for (int k = 0; k < 3; ++k) s.Tick(0.001 * k);
  EXPECT_TRUE(stack.external_force().isZero(1e-12));
  ft.w[0] = 2.0;  // a push along the sensor's x: the sensor reads the reaction
  s.Tick(0.003);
  // The sensor's orientation in the base frame from the FK of the joint readings.
  const control::RobotModel bare =
      control::RobotModel::FromUrdfFile(kArmUrdf, "fr3_link0", "fr3_link8");
  control::KinematicsData kin(bare);
  control::ForwardKinematics(bare, kin, q_);
  const Eigen::Matrix3d R = kin.tip_pose.linear() * input.mount.T_tip_frame.linear();
  EXPECT_TRUE(stack.external_force().isApprox(-R * Eigen::Vector3d(2.0, 0.0, 0.0), 1e-12));
  ASSERT_NE(stack.ft_pose(), nullptr);
}

TEST_F(Arm, AnUnknownControllerIsAUserError) {
  spec_.controller = "telepathy";
  EXPECT_THROW(ArmStack(&arm_, &robot_, spec_), core::UserError);
}

}  // namespace
}  // namespace omniumi::runtime
