#include "control/kinematics.h"

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "core/rotation.h"

namespace omniumi::control {
namespace {

const std::string kFixtures = std::string(OMNIUMI_FIXTURES_DIR) + "/urdf/";
const std::string kArmUrdf = std::string(OMNIUMI_SOURCE_DIR) + "/models/arm/fr3.urdf";

Eigen::VectorXd RandomQ(const RobotModel& m, core::Rng& rng) {
  Eigen::VectorXd q(m.nq());
  for (int i = 0; i < m.nq(); ++i) {
    const double lo = std::isfinite(m.q_lower()[i]) ? m.q_lower()[i] : -3.0;
    const double hi = std::isfinite(m.q_upper()[i]) ? m.q_upper()[i] : 3.0;
    q[i] = rng.Uniform(lo, hi);
  }
  return q;
}

// Potential energy of all moving bodies: V = -sum m_i g . c_i.
double Potential(const RobotModel& m, KinematicsData& d, const Eigen::VectorXd& q) {
  ForwardKinematics(m, d, q);
  double v = 0.0;
  for (int i = 0; i < m.njoints(); ++i) {
    const auto& b = m.joint(i).body;
    v -= b.mass * m.gravity().dot(d.body_pose[static_cast<size_t>(i)] * b.com);
  }
  for (std::size_t s = 0; s < m.mimic_bodies().size(); ++s) {
    const auto& b = m.mimic_bodies()[s].body;
    v -= b.mass * m.gravity().dot(d.mimic_pose[s] * b.com);
  }
  return v;
}

class Chains : public ::testing::TestWithParam<std::tuple<std::string, std::string, std::string>> {
 protected:
  RobotModel Model() const {
    const auto& [file, base, tip] = GetParam();
    return RobotModel::FromUrdfFile(file, base, tip);
  }
};

TEST_P(Chains, JacobianMatchesFiniteDifferences) {
  const RobotModel m = Model();
  KinematicsData d(m), d2(m);
  core::Rng rng(3);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomQ(m, rng);
    ForwardKinematics(m, d, q);
    const Matrix6Xd J = TipJacobian(m, d);
    for (int i = 0; i < m.nq(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      ForwardKinematics(m, d2, qp);
      const Eigen::Isometry3d Tp = d2.tip_pose;
      ForwardKinematics(m, d2, qm);
      const Eigen::Isometry3d Tm = d2.tip_pose;
      const Eigen::Vector3d v = (Tp.translation() - Tm.translation()) / (2 * h);
      const Eigen::Vector3d w = core::LogSO3(Tp.linear() * Tm.linear().transpose()) / (2 * h);
      EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-7);
      EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-7);
    }
  }
}

TEST_P(Chains, GravityTorquesAreTheGradientOfPotentialEnergy) {
  const RobotModel m = Model();
  KinematicsData d(m);
  core::Rng rng(4);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomQ(m, rng);
    const Eigen::VectorXd g = GravityTorques(m, d, q);
    for (int i = 0; i < m.nq(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const double dv = (Potential(m, d, qp) - Potential(m, d, qm)) / (2 * h);
      EXPECT_NEAR(g[i], dv, 1e-6 * (1.0 + std::abs(dv)));
    }
  }
}

TEST_P(Chains, MassMatrixFromRneaIsSymmetricPositiveDefinite) {
  const RobotModel m = Model();
  KinematicsData d(m);
  core::Rng rng(5);
  const Eigen::VectorXd q = RandomQ(m, rng);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nq());
  RobotModel no_gravity = m;
  no_gravity.set_gravity(Eigen::Vector3d::Zero());
  Eigen::MatrixXd M(m.nq(), m.nq());
  for (int i = 0; i < m.nq(); ++i) {
    M.col(i) = Rnea(no_gravity, d, q, zero, Eigen::VectorXd::Unit(m.nq(), i));
  }
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
}

TEST_P(Chains, CoriolisTermsSatisfyThePowerBalance) {
  // d/dt(1/2 qd' M qd) = qd' (tau - g) when qdd = M^-1 (tau - C qd - g); with tau = C qd + g
  // (qdd = 0) kinetic energy changes by 1/2 qd' Mdot qd, and qd' C qd must equal that.
  const RobotModel m = Model();
  RobotModel m0 = m;
  m0.set_gravity(Eigen::Vector3d::Zero());
  KinematicsData d(m0);
  core::Rng rng(6);
  const Eigen::VectorXd q = RandomQ(m, rng);
  Eigen::VectorXd qd(m.nq());
  for (int i = 0; i < m.nq(); ++i) qd[i] = rng.Uniform(-1, 1);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nq());
  const double c_power = qd.dot(Rnea(m0, d, q, qd, zero));
  auto kinetic = [&](const Eigen::VectorXd& qq) {
    Eigen::MatrixXd M(m.nq(), m.nq());
    for (int i = 0; i < m.nq(); ++i)
      M.col(i) = Rnea(m0, d, qq, zero, Eigen::VectorXd::Unit(m.nq(), i));
    return 0.5 * qd.dot(M * qd);
  };
  const double h = 1e-6;
  const double mdot_power = (kinetic(q + h * qd) - kinetic(q - h * qd)) / (2 * h);
  EXPECT_NEAR(c_power, mdot_power, 1e-6 * (1.0 + std::abs(mdot_power)));
}

INSTANTIATE_TEST_SUITE_P(
    Urdf, Chains,
    ::testing::Values(std::make_tuple(kArmUrdf, "fr3_link0", "fr3_link8"),
                      std::make_tuple(kFixtures + "iiwa14_primitive_collision.urdf", "base",
                                      "iiwa_link_ee"),
                      std::make_tuple(kFixtures + "panda.urdf", "panda_link0", "panda_leftfinger")),
    [](const auto& p) { return std::get<1>(p.param) + "_to_" + std::get<2>(p.param); });

}  // namespace
}  // namespace omniumi::control
