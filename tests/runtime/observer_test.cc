#include "runtime/observer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "control/kinematics.h"
#include "runtime/fakes.h"

namespace omniumi::runtime {
namespace {

using ::testing::NiceMock;

const std::string kArmUrdf = std::string(OMNIUMI_SOURCE_DIR) + "/models/arm/fr3.urdf";

// The robot's composition on fake devices: an arm holding still at q_, a gripper at 5 cm, the
// sensing pipeline; every task at 1 kHz on one scheduler.
class ObserverTest : public ::testing::Test {
 protected:
  ObserverTest() : robot_(control::RobotModel::FromUrdfFile(kArmUrdf, "fr3_link0", "fr3_link8")) {
    q_.resize(7);
    q_ << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
    arm_spec_.controller = "hybrid";
    arm_spec_.home = q_;
    arm_spec_.execution.hybrid.rot_stiffness = Eigen::Vector3d::Constant(50.0);
    arm_spec_.execution.hybrid.joint_damping = Eigen::VectorXd::Constant(7, 2.0);
    arm_spec_.tool.translation() = Eigen::Vector3d(0.0, 0.0, 0.1);
    testing::HoldAt(&arm_, &q_);  // the arm holds still at q_ (set by each test)
    gripper_spec_.controller.kp = 0.05;
    gripper_spec_.width_open = 0.08;
    gripper_spec_.r_g = 0.0125;
    gripper_spec_.width_cycle_m = {0.05};
    gripper_spec_.monitor.width_per_rad = 0.0125;
    gripper_.state.width = 0.05;
    dev_.ft = &ft_;
    dev_.ft_pose = &pose_;
    dev_.gripper = &gripper_;
    dev_.tactile_left = &tactile_;
    dev_.tactile_right = &tactile_;
    dev_.tracker = &pose_;
    sensing_spec_.ft_monitor.stuck_samples = 1000000;  // the fake reads the same value
    sensing_spec_.hub.max_age_s.fill(0.01);
  }
  Eigen::Isometry3d Tcp(const Eigen::VectorXd& q) const {
    const control::RobotModel bare =
        control::RobotModel::FromUrdfFile(kArmUrdf, "fr3_link0", "fr3_link8");
    control::KinematicsData kin(bare);
    control::ForwardKinematics(bare, kin, q);
    return kin.tip_pose * arm_spec_.tool;
  }
  control::RobotModel robot_;
  Eigen::VectorXd q_;
  ArmStack::Spec arm_spec_;
  GripperStack::Spec gripper_spec_;
  NiceMock<testing::MockArm> arm_;
  testing::FakeGripper gripper_;
  testing::FakeFt ft_;
  testing::FakePose pose_;
  testing::FakeTactile tactile_;
  SensingDevices dev_;
  SensingPipeline::Spec sensing_spec_;
};

TEST_F(ObserverTest, TheTcpInTheStartFrameTheGripperAndTheFrameWithItsStaleCounts) {
  ArmStack arm(&arm_, &robot_, arm_spec_);
  GripperStack gripper(&gripper_, gripper_spec_);
  SensingPipeline sensing(dev_, sensing_spec_);
  Scheduler s(0.001);
  arm.Register(&s);
  gripper.Register(&s);
  sensing.Register(&s, {1000.0, 1000.0, 1000.0, 1000.0});
  for (int k = 0; k < 5; ++k) s.Tick(0.001 * k);
  Observer observer(&sensing, &arm, &gripper);
  const Eigen::Isometry3d start = observer.Start();
  EXPECT_TRUE(start.isApprox(Tcp(q_), 1e-12));

  q_[3] += 0.1;  // the elbow moves
  s.Tick(0.005);
  Observation obs;
  observer.Observe(0.005, 0.25, 0.03, &obs);
  EXPECT_DOUBLE_EQ(obs.t, 0.25);
  EXPECT_TRUE(obs.T_base_start.isApprox(start, 1e-15));
  EXPECT_TRUE(obs.T_start_tcp.isApprox(start.inverse() * Tcp(q_), 1e-12));
  EXPECT_GT(obs.T_start_tcp.translation().norm(), 0.01);
  EXPECT_DOUBLE_EQ(obs.gripper_width, 0.05);
  EXPECT_DOUBLE_EQ(obs.gripper_command, 0.03);
  for (long c : observer.stale_observations()) EXPECT_EQ(c, 0);

  // 50 ms with no reading: every modality is older than its 10 ms and counted, once per
  // observation.
  observer.Observe(0.055, 0.3, 0.03, &obs);
  observer.Observe(0.056, 0.301, 0.03, &obs);
  for (long c : observer.stale_observations()) EXPECT_EQ(c, 2);
}

TEST_F(ObserverTest, AJointArmHasNoStartFrame) {
  arm_spec_.controller = "joint";
  arm_spec_.joint.stiffness = Eigen::VectorXd::Constant(7, 100.0);
  arm_spec_.joint.damping = Eigen::VectorXd::Constant(7, 10.0);
  ArmStack arm(&arm_, &robot_, arm_spec_);
  GripperStack gripper(&gripper_, gripper_spec_);
  SensingPipeline sensing(dev_, sensing_spec_);
  Observer observer(&sensing, &arm, &gripper);
  EXPECT_THROW(observer.Start(), std::logic_error);
}

}  // namespace
}  // namespace omniumi::runtime
