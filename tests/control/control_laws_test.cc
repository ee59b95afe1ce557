// Fixed-input checks of each control law, and the real-time discipline every controller's
// Update() keeps: no allocation, non-finite inputs hold the last safe command and raise a fault.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/alloc_counter.h"
#include "control/admittance.h"
#include "control/bilateral_gripper.h"
#include "control/cartesian_impedance.h"
#include "control/gripper_position.h"
#include "control/hybrid_impedance.h"
#include "control/ik.h"
#include "control/kinematics.h"
#include "control/virtual_target.h"
#include "core/rng.h"

namespace omniumi::control {
namespace {

const std::string kArmUrdf = std::string(OMNIUMI_SOURCE_DIR) + "/models/arm/fr3.urdf";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class Laws : public ::testing::Test {
 protected:
  Laws() : model_(RobotModel::FromUrdfFile(kArmUrdf, "fr3_link0", "fr3_link8")), kin_(model_) {
    q_home_.resize(7);
    q_home_ << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
    state_.Resize(7);
    state_.q = q_home_;
    cmd_.Resize(7);
    ForwardKinematics(model_, kin_, q_home_);
    home_pose_ = kin_.tip_pose;
  }
  RobotModel model_;
  KinematicsData kin_;
  Eigen::VectorXd q_home_;
  Eigen::Isometry3d home_pose_;
  hal::ArmState state_;
  hal::ArmCommand cmd_;
};

TEST(StiffnessSchedule, DecreasesWithForceBetweenBounds) {
  for (auto shape : {StiffnessSchedule::Shape::kLinear, StiffnessSchedule::Shape::kExponential}) {
    StiffnessSchedule s({2000.0, 300.0, 10.0, shape});
    EXPECT_DOUBLE_EQ(s.Stiffness(0.0), 2000.0);
    double prev = 2000.0;
    for (double f = 0.5; f < 60.0; f += 0.5) {
      const double k = s.Stiffness(f);
      EXPECT_LE(k, prev);
      EXPECT_GE(k, 300.0);
      EXPECT_DOUBLE_EQ(k, s.Stiffness(-f));  // magnitude only
      prev = k;
    }
    EXPECT_NEAR(s.Stiffness(1e3), 300.0, 1e-6);
  }
  EXPECT_DOUBLE_EQ(
      StiffnessSchedule({2000, 300, 10, StiffnessSchedule::Shape::kLinear}).Stiffness(5), 1150.0);
  EXPECT_THROW(StiffnessSchedule({100, 300, 10}), core::UserError);
}

TEST(VirtualTarget, PressingDownPutsTheTargetBelowTheReference) {
  StiffnessSchedule s({2000.0, 400.0, 10.0, StiffnessSchedule::Shape::kLinear});
  Eigen::Isometry3d ref = Eigen::Isometry3d::Identity();
  ref.translation() << 0.5, 0.0, 0.1;
  // The table pushes the tool up with 8 N: f = +8 z (external force on the tool).
  const VirtualTarget vt = ComputeVirtualTarget(s, ref, Eigen::Vector3d(0, 0, 8));
  const double kz = 2000.0 - 1600.0 * 0.8;
  EXPECT_DOUBLE_EQ(vt.stiffness.z(), kz);
  EXPECT_DOUBLE_EQ(vt.stiffness.x(), 2000.0);
  EXPECT_NEAR(vt.pose.translation().z(), 0.1 - 8.0 / kz, 1e-15);
  EXPECT_NEAR(vt.pose.translation().x(), 0.5, 1e-15);
  EXPECT_TRUE(vt.pose.linear().isApprox(ref.linear()));
  // An impedance with that stiffness held at the reference produces f: k (p_ref - p_vt) = f.
  EXPECT_NEAR(vt.stiffness.z() * (ref.translation().z() - vt.pose.translation().z()), 8.0, 1e-12);
}

TEST_F(Laws, DlsIkStepMatchesTheFormula) {
  DlsIk ik(model_, {});
  Eigen::Isometry3d target = home_pose_;
  target.translation() += Eigen::Vector3d(0.01, -0.005, 0.002);
  Eigen::VectorXd q_d(7);
  const core::Vector6d xi = ik.Step(q_home_, target, &q_d);
  const Matrix6Xd J = TipJacobian(model_, kin_);
  Eigen::Matrix<double, 6, 6> A = J * J.transpose();
  A.diagonal().array() += 0.02 * 0.02;
  const Eigen::VectorXd expected = q_home_ + J.transpose() * A.ldlt().solve(xi);
  EXPECT_LT((q_d - expected).norm(), 1e-12);
  EXPECT_NEAR(xi.head<3>().norm(), std::sqrt(0.01 * 0.01 + 0.005 * 0.005 + 0.002 * 0.002), 1e-12);
}

TEST_F(Laws, DlsIkRespectsJointLimitsAndStepLimits) {
  DlsIk::Spec spec;
  spec.max_step_pos = 0.01;
  DlsIk ik(model_, spec);
  Eigen::Isometry3d far = home_pose_;
  far.translation() += Eigen::Vector3d(0, 0, -2.0);  // unreachable
  Eigen::VectorXd q = q_home_, q_d(7);
  for (int i = 0; i < 500; ++i) {
    (void)ik.Step(q, far, &q_d);
    q = q_d;
    for (int j = 0; j < 7; ++j) {
      ASSERT_GE(q[j], model_.q_lower()[j]);
      ASSERT_LE(q[j], model_.q_upper()[j]);
    }
  }
}

TEST_F(Laws, HybridImpedanceTorqueMatchesEquations) {
  HybridImpedanceController::Spec spec;
  spec.joint_stiffness = Eigen::VectorXd::Constant(7, 3.0);
  spec.joint_damping = Eigen::VectorXd::Constant(7, 1.0);
  spec.tau_rate_limit = 0.0;
  HybridImpedanceController c(model_, spec);
  Eigen::Isometry3d target = home_pose_;
  target.translation() += Eigen::Vector3d(0.004, 0.0, -0.003);
  const Eigen::Vector3d kp(1500, 1200, 900);
  ASSERT_TRUE(c.SetTarget(target, kp).ok());
  state_.qd.setConstant(0.05);
  ASSERT_TRUE(c.Update(0.0, state_, &cmd_).ok());
  // Recompute: q_d by one DLS step, gains from J, RNEA for C + g.
  DlsIk ik(model_, spec.ik);
  Eigen::VectorXd q_d(7);
  (void)ik.Step(q_home_, target, &q_d);
  const Matrix6Xd J = TipJacobian(model_, kin_);
  Eigen::Matrix<double, 6, 1> kx, dx;
  kx << kp, spec.rot_stiffness;
  dx = 2.0 * kx.cwiseSqrt();
  const Eigen::MatrixXd Kq =
      J.transpose() * kx.asDiagonal() * J + 3.0 * Eigen::MatrixXd::Identity(7, 7);
  const Eigen::MatrixXd Dq =
      J.transpose() * dx.asDiagonal() * J + 1.0 * Eigen::MatrixXd::Identity(7, 7);
  KinematicsData d(model_);
  const Eigen::VectorXd tau = Kq * (q_d - q_home_) + Dq * (-state_.qd) +
                              Rnea(model_, d, q_home_, state_.qd, Eigen::VectorXd::Zero(7));
  EXPECT_LT((cmd_.tau - tau).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(Laws, CartesianImpedanceAtTargetAtRestIsGravityOnly) {
  CartesianImpedanceController c(model_, {});
  ASSERT_TRUE(c.SetTarget(home_pose_, Eigen::Vector3d::Constant(2000)).ok());
  ASSERT_TRUE(c.Update(0.0, state_, &cmd_).ok());
  EXPECT_LT((cmd_.tau - GravityTorques(model_, kin_, q_home_)).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(Laws, CartesianImpedancePullsTowardsTheTarget) {
  CartesianImpedanceController::Spec spec;
  spec.filter_alpha = 1.0;  // unfiltered, for a fixed-input check
  spec.nullspace_stiffness = 0.0;
  spec.tau_rate_limit = 0.0;
  CartesianImpedanceController c(model_, spec);
  Eigen::Isometry3d target = home_pose_;
  target.translation().z() += 0.01;
  ASSERT_TRUE(c.SetTarget(target, Eigen::Vector3d::Constant(2000)).ok());
  ASSERT_TRUE(c.Update(0.0, state_, &cmd_).ok());
  const Eigen::VectorXd tau_task = cmd_.tau - GravityTorques(model_, kin_, q_home_);
  ForwardKinematics(model_, kin_, q_home_);
  const Matrix6Xd J = TipJacobian(model_, kin_);
  core::Vector6d f;
  f << 0, 0, 20.0, 0, 0, 0;  // K e = 2000 N/m * 1 cm, up
  EXPECT_LT((tau_task - J.transpose() * f).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(Laws, AdmittanceComplyesWithExternalForce) {
  AdmittanceController::Spec spec;
  AdmittanceController c(model_, spec);
  ASSERT_TRUE(c.SetTarget(home_pose_, Eigen::Vector3d::Constant(1000)).ok());
  // Held at home by a perfect position loop (the state does not move): after the filter
  // settles, the commanded pose is displaced by f / K along the force.
  for (int i = 0; i < 5000; ++i)
    ASSERT_TRUE(c.Update(0.001 * i, state_, Eigen::Vector3d(0, 0, 10), &cmd_).ok());
  EXPECT_NEAR(c.commanded_pose().translation().z() - home_pose_.translation().z(), 0.01, 1e-4);
}

TEST(BilateralGripperLaw, SlavePdAndReflectedMasterTorque) {
  BilateralGripper::Spec spec;
  spec.kp = 0.5;
  spec.kd = 0.01;
  spec.b = 10.0;
  spec.delta = 0.1;
  spec.a = 5.0;
  spec.b_l = 0.001;
  BilateralGripper g(spec);
  hal::GripperState master, slave;
  master.motor_angle = 0.3;
  master.motor_velocity = 0.2;
  slave.motor_angle = 2.5;
  slave.motor_velocity = 1.0;
  slave.motor_current = 1.0;  // 0.2 N m measured at the slave
  hal::GripperCommand mc, sc;
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(g.Update(0.001 * i, master, slave, &mc, &sc).ok());
  const double tau_s = 0.5 * (10 * 0.3 - 2.5 - 0.1) + 0.01 * (10 * 0.2 - 1.0);
  EXPECT_NEAR(g.slave_torque(), tau_s, 1e-12);
  EXPECT_NEAR(sc.motor_current, tau_s / spec.k_tau_slave, 1e-12);
  EXPECT_NEAR(g.filtered_slave_torque(), 0.2, 1e-9);  // steady filter output
  EXPECT_NEAR(g.master_torque(), -0.2 / 5.0 + 0.001 * 0.2, 1e-9);
  EXPECT_NEAR(mc.motor_current, g.master_torque() / spec.k_tau_master, 1e-12);
}

TEST(BilateralGripperLaw, NanHoldsAndCurrentLimits) {
  BilateralGripper g({});
  hal::GripperState master, slave;
  master.motor_angle = 10.0;  // huge error -> current limit
  hal::GripperCommand mc, sc;
  ASSERT_TRUE(g.Update(0, master, slave, &mc, &sc).ok());
  EXPECT_DOUBLE_EQ(sc.motor_current, 2.5);
  const auto held = sc;
  slave.motor_angle = kNaN;
  EXPECT_FALSE(g.Update(0.001, master, slave, &mc, &sc).ok());
  EXPECT_TRUE(g.faulted());
  EXPECT_EQ(sc.motor_current, held.motor_current);
  EXPECT_THROW(BilateralGripper({.a = 0.0}), core::UserError);
}

// Every arm controller: allocation-free Update, NaN state -> last command held + fault.
TEST_F(Laws, ArmControllersAreAllocationFreeAndHoldOnNaN) {
  HybridImpedanceController hybrid(model_, {});
  CartesianImpedanceController cart(model_, {});
  AdmittanceController adm(model_, {});
  Eigen::Isometry3d target = home_pose_;
  target.translation().x() += 0.01;
  ASSERT_TRUE(
      hybrid.SetTarget(target, Eigen::Vector3d::Constant(1000), core::Vector6d::Constant(0.01))
          .ok());
  ASSERT_TRUE(cart.SetTarget(target, Eigen::Vector3d::Constant(1000)).ok());
  ASSERT_TRUE(adm.SetTarget(target, Eigen::Vector3d::Constant(1000)).ok());
  state_.qd.setConstant(0.1);
  auto run = [&](int tick) {
    const double t = 0.001 * tick;
    EXPECT_TRUE(hybrid.Update(t, state_, &cmd_).ok());
    EXPECT_TRUE(cart.Update(t, state_, &cmd_).ok());
    EXPECT_TRUE(adm.Update(t, state_, Eigen::Vector3d(0, 0, 2), &cmd_).ok());
  };
  run(0);  // first tick initialises
  const long before = omniumi::testing::AllocationCount();
  for (int i = 1; i < 200; ++i) run(i);
  EXPECT_EQ(omniumi::testing::AllocationCount() - before, 0);

  for (int which = 0; which < 3; ++which) {
    hal::ArmState bad = state_;
    bad.qd[2] = kNaN;
    hal::ArmCommand out;
    out.Resize(7);
    core::Status s;
    Eigen::VectorXd last;
    if (which == 0) {
      (void)hybrid.Update(0.3, state_, &out);
      last = out.tau;
      s = hybrid.Update(0.301, bad, &out);
      EXPECT_TRUE(hybrid.faulted());
    } else if (which == 1) {
      (void)cart.Update(0.3, state_, &out);
      last = out.tau;
      s = cart.Update(0.301, bad, &out);
      EXPECT_TRUE(cart.faulted());
    } else {
      (void)adm.Update(0.3, state_, Eigen::Vector3d::Zero(), &out);
      last = out.tau;
      s = adm.Update(0.301, bad, Eigen::Vector3d::Zero(), &out);
      EXPECT_TRUE(adm.faulted());
    }
    EXPECT_EQ(s.code(), core::StatusCode::kFault) << which;
    EXPECT_EQ(out.tau, last) << which;
  }
}

TEST(GripperLaws, BilateralAndPositionUpdatesDoNotAllocate) {
  BilateralGripper bg({});
  GripperPositionController pos({});
  hal::GripperState m, s;
  hal::GripperCommand mc, sc;
  (void)bg.Update(0, m, s, &mc, &sc);
  const long before = omniumi::testing::AllocationCount();
  for (int i = 1; i < 1000; ++i) {
    m.motor_angle = 0.001 * i;
    (void)bg.Update(0.001 * i, m, s, &mc, &sc);
    (void)pos.Update(0.001 * i, s, &sc);
  }
  EXPECT_EQ(omniumi::testing::AllocationCount() - before, 0);
}

TEST_F(Laws, ControllersClampToTorqueLimits) {
  HybridImpedanceController::Spec spec;
  spec.tau_rate_limit = 0.0;
  HybridImpedanceController c(model_, spec);
  Eigen::Isometry3d far = home_pose_;
  far.translation().x() += 0.05;
  ASSERT_TRUE(c.SetTarget(far, Eigen::Vector3d::Constant(1e6)).ok());
  ASSERT_TRUE(c.Update(0, state_, &cmd_).ok());
  for (int i = 0; i < 7; ++i) EXPECT_LE(std::abs(cmd_.tau[i]), model_.effort_limit()[i] + 1e-12);
  EXPECT_DOUBLE_EQ(cmd_.tau.cwiseAbs().maxCoeff(), 87.0);
}

TEST_F(Laws, IkConvergesForAtLeast95PercentOf1000RandomReachableTargets) {
  DlsIk::Spec spec;
  spec.max_iterations = 300;
  DlsIk ik(model_, spec);
  core::Rng rng(99);
  int ok = 0;
  Eigen::VectorXd q(7), q_goal(7);
  for (int trial = 0; trial < 1000; ++trial) {
    for (int i = 0; i < 7; ++i)
      q_goal[i] = rng.Uniform(model_.q_lower()[i] + 0.05, model_.q_upper()[i] - 0.05);
    ForwardKinematics(model_, kin_, q_goal);
    const Eigen::Isometry3d target = kin_.tip_pose;
    if (ik.Solve(q_home_, target, &q)) {
      ++ok;
      ForwardKinematics(model_, kin_, q);
      ASSERT_LT((kin_.tip_pose.translation() - target.translation()).norm(), 1e-5);
    }
  }
  std::printf(
      "IK converged for %d / 1000 random reachable targets (%d iterations, %d restarts on the "
      "last)\n",
      ok, ik.iterations(), ik.restarts_used());
  EXPECT_GE(ok, 950);
}

}  // namespace
}  // namespace omniumi::control
