#include "sensors/wrench.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rng.h"
#include "sensors/grasp_force.h"

namespace omniumi::sensors {
namespace {

Eigen::Matrix3d Rot(const Eigen::Vector3d& w) { return core::ExpSO3(w); }

TEST(TransformWrench, PureForceOffsetCreatesTheHandComputedMoment) {
  // EE 0.1 m along sensor z, same axes; a force of 10 N along sensor x applied... measured at the
  // sensor as f = (10, 0, 0), tau = 0 means the line of action passes through the sensor origin:
  // about the EE origin the moment is tau_ee = tau_s - p x f = -(0,0,0.1) x (10,0,0) = (0,-1,0).
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << 0, 0, 0.1;
  Vector6d w;
  w << 10, 0, 0, 0, 0, 0;
  const Vector6d e = TransformWrench(T, w);
  EXPECT_TRUE(e.head<3>().isApprox(Eigen::Vector3d(10, 0, 0)));
  EXPECT_TRUE(e.tail<3>().isApprox(Eigen::Vector3d(0, -1, 0)));
}

TEST(TransformWrench, RotationOnly) {
  // EE rotated 90 deg about z in the sensor frame: sensor x = EE -y.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Rot({0, 0, std::numbers::pi / 2});
  Vector6d w;
  w << 1, 0, 0, 0, 0.5, 0;
  const Vector6d e = TransformWrench(T, w);
  EXPECT_LT((e.head<3>() - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  EXPECT_LT((e.tail<3>() - Eigen::Vector3d(0.5, 0, 0)).norm(), 1e-12);
}

TEST(TransformWrench, AForceAtTheEeOriginHasNoMomentThere) {
  core::Rng rng(3);
  for (int i = 0; i < 50; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Rot({rng.Normal(), rng.Normal(), rng.Normal()});
    T.translation() << rng.Normal(), rng.Normal(), rng.Normal();
    const Eigen::Vector3d f(rng.Normal(), rng.Normal(), rng.Normal());
    Vector6d w;  // force f through the EE origin, seen at the sensor: moment p x f
    w << f, T.translation().cross(f);
    const Vector6d e = TransformWrench(T, w);
    EXPECT_LT(e.tail<3>().norm(), 1e-12);
    EXPECT_LT((e.head<3>() - T.linear().transpose() * f).norm(), 1e-12);
  }
}

TEST(PayloadIdentifier, RecoversKnownParametersFromNoisySyntheticPoses) {
  PayloadParams truth;
  truth.mass = 0.646;
  truth.com << 0.002, -0.001, 0.048;
  truth.force_bias << 0.8, -1.2, 2.0;
  truth.torque_bias << 0.02, -0.01, 0.005;
  const Eigen::Vector3d g(0, 0, -9.81);
  core::Rng rng(5);
  PayloadIdentifier id(g);
  for (int pose = 0; pose < 10; ++pose) {
    const Eigen::Matrix3d R =
        Rot(Eigen::Vector3d(rng.Normal(), rng.Normal(), rng.Normal()).normalized() *
            rng.Uniform(0.3, 3.0));
    // 1000 samples of 0.03 N / 0.0005 N m noise averaged per pose.
    Vector6d mean = Vector6d::Zero();
    for (int s = 0; s < 1000; ++s) {
      Vector6d w = PayloadWrench(truth, R, g);
      for (int k = 0; k < 3; ++k) w[k] += rng.Normal(0, 0.03);
      for (int k = 3; k < 6; ++k) w[k] += rng.Normal(0, 0.0005);
      mean += w / 1000.0;
    }
    id.AddPose(R, mean);
  }
  const PayloadParams p = id.Solve();
  EXPECT_NEAR(p.mass, truth.mass, 1e-3);
  EXPECT_LT((p.com - truth.com).norm(), 5e-4);
  EXPECT_LT((p.force_bias - truth.force_bias).norm(), 5e-3);
  EXPECT_LT((p.torque_bias - truth.torque_bias).norm(), 1e-4);
  EXPECT_LT(id.rms_residual(), 0.01);
}

TEST(PayloadIdentifier, DegeneratePosesAreRejected) {
  PayloadIdentifier id;
  PayloadParams p;
  p.mass = 1.0;
  for (double a : {0.0, 0.5, 1.0, 1.5}) {
    // Rotations about the gravity axis only: mass and bias cannot be told apart.
    const Eigen::Matrix3d R = Rot({0, 0, a});
    id.AddPose(R, PayloadWrench(p, R, {0, 0, -9.81}));
  }
  EXPECT_THROW((void)id.Solve(), core::UserError);
  EXPECT_THROW((void)PayloadIdentifier().Solve(), core::UserError);
}

TEST(WrenchCompensator, RemovesGravityAndBiasInAnyOrientation) {
  PayloadParams p;
  p.mass = 0.7;
  p.com << 0, 0, 0.05;
  p.force_bias << 1, 2, 3;
  WrenchCompensator::Spec spec;
  spec.payload = p;
  WrenchCompensator c(spec);
  Vector6d out;
  const Eigen::Matrix3d R = Rot({0.4, -1.1, 0.3});
  for (int i = 0; i < 10; ++i)
    ASSERT_TRUE(c.Update(R, PayloadWrench(p, R, spec.g_world), &out).ok());
  EXPECT_LT(out.norm(), 1e-9);
  // With an extra contact force it comes through.
  Vector6d contact = Vector6d::Zero();
  contact.head<3>() << 0, 0, 5;
  for (int i = 0; i < 2000; ++i)
    (void)c.Update(R, PayloadWrench(p, R, spec.g_world) + contact, &out);
  EXPECT_LT((out - contact).norm(), 1e-6);
  Vector6d nan = Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(c.Update(R, nan, &out).ok());
  EXPECT_TRUE(out.allFinite());
}

TEST(GraspForce, FormulaAndFrictionCompensation) {
  GraspForceEstimator::Spec spec;
  spec.k_tau = 0.2;
  spec.r_g = 0.0125;
  GraspForceEstimator e(spec);
  EXPECT_DOUBLE_EQ(e.Raw(1.0), 16.0);  // 0.2 N m/A * 1 A / 0.0125 m
  double f = 0;
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(e.Update(1.0, 0.0, &f).ok());
  EXPECT_NEAR(f, 16.0, 1e-9);
  spec.friction_compensation = true;
  spec.coulomb_Nm = 0.01;
  spec.viscous_Nms = 0.002;
  GraspForceEstimator ec(spec);
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(ec.Update(1.0, 2.0, &f).ok());
  EXPECT_NEAR(f, (0.2 - 0.01 - 0.004) / 0.0125, 1e-9);
  EXPECT_FALSE(ec.Update(std::nan(""), 0.0, &f).ok());
  EXPECT_THROW(GraspForceEstimator({.k_tau = 0.0}), core::UserError);
}

}  // namespace
}  // namespace omniumi::sensors
