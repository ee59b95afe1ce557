#include "control/joint_impedance.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/alloc_counter.h"
#include "control/kinematics.h"

namespace omniumi::control {
namespace {

const std::string kArmUrdf = std::string(OMNIUMI_SOURCE_DIR) + "/models/arm/fr3.urdf";

class JointImpedance : public ::testing::Test {
 protected:
  JointImpedance() : model_(RobotModel::FromUrdfFile(kArmUrdf, "fr3_link0", "fr3_link8")) {
    spec_.stiffness = Eigen::VectorXd::Constant(7, 100.0);
    spec_.damping = Eigen::VectorXd::Constant(7, 10.0);
    spec_.tau_rate_limit = 0.0;
    state_.Resize(7);
    cmd_.Resize(7);
    q_home_ << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  }
  RobotModel model_;
  JointImpedanceController::Spec spec_;
  hal::ArmState state_;
  hal::ArmCommand cmd_;
  Eigen::Matrix<double, 7, 1> q_home_;
};

TEST_F(JointImpedance, AtTargetCommandsGravityOnly) {
  JointImpedanceController c(model_, spec_);
  ASSERT_TRUE(c.SetTarget(q_home_, Eigen::VectorXd::Zero(7)).ok());
  state_.q = q_home_;
  ASSERT_TRUE(c.Update(0.0, state_, &cmd_).ok());
  KinematicsData d(model_);
  EXPECT_TRUE(cmd_.tau.isApprox(GravityTorques(model_, d, q_home_), 1e-12));
}

TEST_F(JointImpedance, SpringAndDamperOnFixedInputs) {
  spec_.gravity_compensation = false;
  JointImpedanceController c(model_, spec_);
  ASSERT_TRUE(c.SetTarget(Eigen::VectorXd::Constant(7, 0.1), Eigen::VectorXd::Zero(7)).ok());
  state_.q.setZero();
  state_.qd.setConstant(0.5);
  ASSERT_TRUE(c.Update(0.0, state_, &cmd_).ok());
  // 100 * 0.1 - 10 * 0.5 = 5 N m on every joint.
  EXPECT_TRUE(cmd_.tau.isApprox(Eigen::VectorXd::Constant(7, 5.0), 1e-12));
}

TEST_F(JointImpedance, ClampsToEffortLimitsAndRateLimit) {
  spec_.gravity_compensation = false;
  spec_.stiffness.setConstant(1e4);
  spec_.tau_rate_limit = 1000.0;
  JointImpedanceController c(model_, spec_);
  ASSERT_TRUE(c.SetTarget(Eigen::VectorXd::Constant(7, 1.0), Eigen::VectorXd::Zero(7)).ok());
  state_.q.setZero();
  ASSERT_TRUE(c.Update(0.0, state_, &cmd_).ok());
  EXPECT_DOUBLE_EQ(cmd_.tau[0], 87.0);  // URDF effort limit
  EXPECT_DOUBLE_EQ(cmd_.tau[6], 12.0);
  state_.q.setConstant(2.0);  // error flips sign: rate limit allows 1 N m per 1 ms
  ASSERT_TRUE(c.Update(0.001, state_, &cmd_).ok());
  EXPECT_NEAR(cmd_.tau[0], 86.0, 1e-9);
}

TEST_F(JointImpedance, NonFiniteStateHoldsLastCommandAndFaults) {
  JointImpedanceController c(model_, spec_);
  ASSERT_TRUE(c.SetTarget(q_home_, Eigen::VectorXd::Zero(7)).ok());
  state_.q = q_home_;
  ASSERT_TRUE(c.Update(0.0, state_, &cmd_).ok());
  const Eigen::VectorXd last = cmd_.tau;
  state_.q[3] = std::numeric_limits<double>::quiet_NaN();
  const auto s = c.Update(0.001, state_, &cmd_);
  EXPECT_EQ(s.code(), core::StatusCode::kFault);
  EXPECT_TRUE(c.faulted());
  EXPECT_EQ(cmd_.tau, last);
}

TEST_F(JointImpedance, BadSpecIsAUserError) {
  spec_.stiffness = Eigen::VectorXd::Constant(6, 1.0);
  EXPECT_THROW(JointImpedanceController(model_, spec_), core::UserError);
  spec_.stiffness = Eigen::VectorXd::Constant(7, -1.0);
  EXPECT_THROW(JointImpedanceController(model_, spec_), core::UserError);
}

TEST_F(JointImpedance, UpdateDoesNotAllocate) {
  spec_.coriolis_compensation = true;
  spec_.tau_rate_limit = 1000.0;
  JointImpedanceController c(model_, spec_);
  ASSERT_TRUE(c.SetTarget(q_home_, Eigen::VectorXd::Zero(7)).ok());
  state_.q = q_home_;
  state_.qd.setConstant(0.1);
  const long before = omniumi::testing::AllocationCount();
  for (int i = 0; i < 100; ++i) (void)c.Update(0.001 * i, state_, &cmd_);
  EXPECT_EQ(omniumi::testing::AllocationCount() - before, 0);
}

}  // namespace
}  // namespace omniumi::control
