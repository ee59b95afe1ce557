#include "runtime/chain_pose.h"

#include <gtest/gtest.h>

#include <string>

#include "control/kinematics.h"

namespace omniumi::runtime {
namespace {

const std::string kArmUrdf = std::string(OMNIUMI_SOURCE_DIR) + "/models/arm/fr3.urdf";

class ChainPoseTest : public ::testing::Test {
 protected:
  ChainPoseTest() : chain_(control::RobotModel::FromUrdfFile(kArmUrdf, "fr3_link0", "fr3_link8")) {
    home_.resize(7);
    home_ << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
    spec_.T_world_base.translation() = Eigen::Vector3d(0.1, -0.2, 0.7);
    spec_.T_world_base.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).matrix();
    spec_.T_tip_frame.translation() = Eigen::Vector3d(0.0, 0.0, 0.02);
    spec_.T_tip_frame.linear() = Eigen::AngleAxisd(0.52, Eigen::Vector3d::UnitZ()).matrix();
  }
  hal::ArmState Reading(double t, double dq) const {
    hal::ArmState s;
    s.Resize(7);
    s.stamp = t;
    s.q = home_;
    s.q[3] += dq;
    return s;
  }
  Eigen::Isometry3d Expected(double dq) {
    control::KinematicsData kin(chain_);
    Eigen::VectorXd q = home_;
    q[3] += dq;
    control::ForwardKinematics(chain_, kin, q);
    return spec_.T_world_base * kin.tip_pose * spec_.T_tip_frame;
  }
  control::RobotModel chain_;
  Eigen::VectorXd home_;
  ChainPose::Spec spec_;
};

TEST_F(ChainPoseTest, InvalidBeforeAnyReading) {
  ChainPose pose(chain_, spec_);
  hal::PoseSample p;
  ASSERT_TRUE(pose.Read(0.0, &p).ok());
  EXPECT_FALSE(p.valid);
}

TEST_F(ChainPoseTest, TheFrameIsTheBaseTimesTheFkTimesTheMount) {
  ChainPose pose(chain_, spec_);
  pose.Push(Reading(0.0, 0.2));
  hal::PoseSample p;
  ASSERT_TRUE(pose.Read(0.0, &p).ok());
  ASSERT_TRUE(p.valid);
  EXPECT_TRUE(p.pose.isApprox(Expected(0.2), 1e-14));
  EXPECT_FALSE(p.pose.isApprox(Expected(0.0), 1e-6));
}

TEST_F(ChainPoseTest, InTheBaseFrameTheWorldPoseOfTheBaseIsLeftOut) {
  ChainPose pose(chain_, spec_);
  Eigen::Isometry3d T_base_frame;
  EXPECT_FALSE(pose.ReadInBase(0.0, &T_base_frame));
  pose.Push(Reading(0.0, 0.2));
  ASSERT_TRUE(pose.ReadInBase(0.0, &T_base_frame));
  EXPECT_TRUE((spec_.T_world_base * T_base_frame).isApprox(Expected(0.2), 1e-14));
  EXPECT_FALSE(T_base_frame.isApprox(Expected(0.2), 1e-3));  // the base is moved and turned
}

TEST_F(ChainPoseTest, TheLagPicksTheReadingOfTheStateTheSampleDescribes) {
  spec_.lag_s = 0.001;
  ChainPose pose(chain_, spec_);
  hal::PoseSample p;
  pose.Push(Reading(0.000, 0.00));
  // Only one reading: the nearest is that one.
  ASSERT_TRUE(pose.Read(0.000, &p).ok());
  EXPECT_TRUE(p.pose.isApprox(Expected(0.00), 1e-14));
  pose.Push(Reading(0.001, 0.01));
  pose.Push(Reading(0.002, 0.02));
  ASSERT_TRUE(pose.Read(0.002, &p).ok());  // asks for 0.001
  EXPECT_TRUE(p.pose.isApprox(Expected(0.01), 1e-14));
  // More readings than kept: the oldest are gone, the nearest kept one answers.
  for (int k = 3; k < 10; ++k) pose.Push(Reading(0.001 * k, 0.01 * k));
  ASSERT_TRUE(pose.Read(0.0, &p).ok());
  EXPECT_TRUE(p.pose.isApprox(Expected(0.01 * (10 - ChainPose::kKept)), 1e-14));
  ASSERT_TRUE(pose.Read(0.0094, &p).ok());  // asks for 0.0084: nearest 0.008
  EXPECT_TRUE(p.pose.isApprox(Expected(0.08), 1e-14));
}

}  // namespace
}  // namespace omniumi::runtime
