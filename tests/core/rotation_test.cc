#include "core/rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rng.h"

namespace omniumi::core {
namespace {

Eigen::Matrix3d RandomRotation(Rng& rng) {
  Eigen::Vector3d w(rng.Normal(), rng.Normal(), rng.Normal());
  return ExpSO3(w.normalized() * rng.Uniform(0.0, 3.1));
}

TEST(Rotation, ExpLogRoundTrip) {
  Rng rng(1);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Matrix3d R = RandomRotation(rng);
    EXPECT_TRUE(ExpSO3(LogSO3(R)).isApprox(R, 1e-10));
  }
}

TEST(Rotation, ExpOfQuarterTurnAboutZ) {
  const Eigen::Matrix3d R = ExpSO3(Eigen::Vector3d(0, 0, std::numbers::pi / 2));
  EXPECT_NEAR((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
}

TEST(Rotation, Rot6dRoundTripAndOrthonormalises) {
  Rng rng(2);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Matrix3d R = RandomRotation(rng);
    EXPECT_TRUE(FromRot6d(ToRot6d(R)).isApprox(R, 1e-12));
  }
  Vector6d skewed;
  skewed << 2, 0, 0, 0.3, 1, 0;  // not unit, not orthogonal
  const Eigen::Matrix3d R = FromRot6d(skewed);
  EXPECT_TRUE((R.transpose() * R).isIdentity(1e-12));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d::UnitX()));
}

TEST(Rotation, PoseErrorPointsFromActualToTarget) {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() << 1, 2, 3;
  target.linear() = ExpSO3(Eigen::Vector3d(0, 0, 0.3));
  const Eigen::Isometry3d actual = Eigen::Isometry3d::Identity();
  const Vector6d xi = PoseError(target, actual);
  EXPECT_TRUE(xi.head<3>().isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(xi.tail<3>().isApprox(Eigen::Vector3d(0, 0, 0.3)));
  EXPECT_TRUE(PoseError(target, target).isZero(1e-12));
}

}  // namespace
}  // namespace omniumi::core
