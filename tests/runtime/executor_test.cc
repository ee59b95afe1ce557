#include "runtime/executor.h"

#include <gtest/gtest.h>

#include <numbers>

namespace omniumi::runtime {
namespace {

control::StiffnessSchedule::Spec Schedule() {
  control::StiffnessSchedule::Spec s;
  s.k_max = 2000.0;
  s.k_min = 400.0;
  s.f_scale = 10.0;
  return s;
}

TEST(TargetExecutor, HoldsTheStartPoseThenMovesToEachActionOverItsPeriod) {
  TargetExecutor ex(Schedule(), 0.1);
  Eigen::Isometry3d T;
  Eigen::Vector3d k;
  EXPECT_FALSE(ex.Target(0.0, &T, &k));
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.translation() = Eigen::Vector3d(0.5, 0.0, 0.3);
  ex.Start(start);
  ASSERT_TRUE(ex.Target(1.0, &T, &k));
  EXPECT_TRUE(T.isApprox(start, 1e-12));
  EXPECT_TRUE(k.isApprox(Eigen::Vector3d::Constant(2000.0), 1e-12));
  // 10 cm along the start frame's x with no force, rotated 90 degrees about z.
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  goal.translation() = Eigen::Vector3d(0.1, 0.0, 0.0);
  goal.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).matrix();
  ex.Command(1.0, goal, Eigen::Vector3d::Zero());
  ASSERT_TRUE(ex.Target(1.05, &T, &k));
  EXPECT_NEAR(T.translation().x(), 0.55, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(T.linear()).angle(), std::numbers::pi / 4, 1e-9);
  ASSERT_TRUE(ex.Target(1.2, &T, &k));
  EXPECT_TRUE(T.isApprox(start * goal, 1e-12));
}

TEST(TargetExecutor, APredictedForceSoftensAndOffsetsTheTarget) {
  TargetExecutor ex(Schedule(), 0.1);
  ex.Start(Eigen::Isometry3d::Identity());
  ex.Command(0.0, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0.0, 0.0, -10.0));
  Eigen::Isometry3d T;
  Eigen::Vector3d k;
  ASSERT_TRUE(ex.Target(0.1, &T, &k));
  EXPECT_LT(k.z(), 2000.0);
  EXPECT_GE(k.z(), 400.0);
  // The virtual target is offset from the reference against the predicted force, by f / k_z.
  EXPECT_NEAR(T.translation().z(), 10.0 / k.z(), 1e-12);
  // Half way the stiffness is the mean of the two.
  ex.Command(0.1, Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero());
  ASSERT_TRUE(ex.Target(0.15, &T, &k));
  EXPECT_NEAR(k.x(), 2000.0, 1e-9);
}

TEST(TargetExecutor, RefusesANonPositivePeriod) {
  EXPECT_THROW(TargetExecutor(Schedule(), 0.0), core::UserError);
}

}  // namespace
}  // namespace omniumi::runtime
