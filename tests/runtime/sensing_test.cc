#include "runtime/sensing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "runtime/fakes.h"

namespace omniumi::runtime {
namespace {

using testing::FakeFt;
using testing::FakeGripper;
using testing::FakePose;
using testing::FakeTactile;

class Sensing : public ::testing::Test {
 protected:
  Sensing() {
    dev_.ft = &ft_;
    dev_.ft_pose = &ft_pose_;
    dev_.gripper = &gripper_;
    dev_.tactile_left = &tac_;
    dev_.tactile_right = &tac_;
    dev_.tracker = &tracker_;
    spec_.compensator.payload.mass = 0.5;
    spec_.compensator.cutoff_hz = 200.0;
    spec_.ft_stop_after_s = 0.05;
    spec_.ft_monitor.stuck_samples = 1000000;  // the fake reads the same value every time
    spec_.gripper_stop_after_s = 0.05;
    spec_.gripper_monitor.width_per_rad = 0.0125;
    gripper_.state.width = 0.08;
  }
  // n ticks of 1 ms from t0, every read at 1 kHz.
  void Run(SensingPipeline& p, double t0, int n) {
    for (int k = 0; k < n; ++k) {
      const double t = t0 + 0.001 * k;
      (void)p.ReadFt(t);
      (void)p.ReadGripper(t);
      (void)p.ReadTactile(t);
      (void)p.ReadTracker(t);
    }
  }
  FakeFt ft_;
  FakePose ft_pose_, tracker_;
  FakeGripper gripper_;
  FakeTactile tac_;
  SensingDevices dev_;
  SensingPipeline::Spec spec_;
};

TEST_F(Sensing, TaresTheBiasWhileStillThenCompensatesTheGravityOfThePayload) {
  // The sensor carries 0.5 kg, upright, and reads a bias of (1, -2, 0.5) N on top.
  const Eigen::Vector3d bias(1.0, -2.0, 0.5);
  ft_.w.head<3>() = bias + Eigen::Vector3d(0.0, 0.0, -0.5 * 9.81);
  spec_.tare_seconds = 0.1;
  SensingLog log;
  spec_.log = &log;
  SensingPipeline p(dev_, spec_);
  EXPECT_FALSE(p.tared());
  Run(p, 0.0, 101);
  EXPECT_TRUE(p.tared());
  EXPECT_TRUE(p.compensator_spec().payload.force_bias.isApprox(bias, 1e-12));
  EXPECT_TRUE(log.raw.ft.empty());  // the log starts at the end of the tare
  // A 3 N push along x after the tare reads as 3 N (the compensator's low-pass has settled).
  ft_.w[0] += 3.0;
  Run(p, 0.101, 50);
  sensors::ObservationFrame f;
  p.Assemble(0.151, &f);
  EXPECT_NEAR(f.wrench[0], 3.0, 1e-6);
  EXPECT_NEAR(f.wrench[2], 0.0, 1e-6);
  EXPECT_EQ(log.raw.ft.size(), 50u);
  EXPECT_EQ(log.raw.ft_pose.size(), 50u);
  EXPECT_EQ(log.wrench_ee.size(), 50u);
}

TEST_F(Sensing, AnUnusableForceSensorStopsAfterItsStreakAndAMissingPoseIsNotUsed) {
  SensingPipeline p(dev_, spec_);
  ft_.w[0] = 2.0;
  Run(p, 0.0, 20);
  sensors::ObservationFrame f;
  p.Assemble(0.02, &f);
  EXPECT_NEAR(f.wrench[0], 2.0, 0.5);
  // Without the sensor's orientation the reading is not compensated: the wrench holds.
  ft_pose_.valid = false;
  ft_.w[0] = 9.0;
  Run(p, 0.02, 20);
  p.Assemble(0.04, &f);
  EXPECT_LT(f.wrench[0], 2.5);
  ft_pose_.valid = true;
  ft_.w[0] = std::numeric_limits<double>::quiet_NaN();
  Run(p, 0.04, 30);
  EXPECT_FALSE(p.ft_streak().stop);
  EXPECT_GT(p.ft_fault_counts()[1], 0);  // non-finite
  Run(p, 0.07, 30);
  EXPECT_TRUE(p.ft_streak().stop);
  EXPECT_NEAR(p.ft_streak().since, 0.04, 1e-9);
}

TEST_F(Sensing, GraspForceComesFromTheMeasuredCurrentAndASpikeIsFlagged) {
  SensingPipeline p(dev_, spec_);
  gripper_.state.motor_current = 1.0;
  gripper_.state.current_command = 1.0;
  Run(p, 0.0, 300);
  sensors::ObservationFrame f;
  p.Assemble(0.3, &f);
  // F = k_tau i / r_g at a stalled motor: 0.2 * 1 / 0.0125 = 16 N (after the 30 Hz filter).
  EXPECT_NEAR(f.gripper.grasp_force, 16.0, 0.2);
  EXPECT_DOUBLE_EQ(f.gripper.width, 0.08);
  // The sensor reads 3 A off what the driver applied: a spike, not used.
  gripper_.state.motor_current = 4.0;
  Run(p, 0.3, 1);
  EXPECT_EQ(p.gripper_fault_counts()[5], 1);  // kFaultSpike
}

TEST_F(Sensing, ALostTrackerReportsNoPose) {
  spec_.hub.max_age_s[sensors::kTrajectory] = 0.01;
  SensingPipeline p(dev_, spec_);
  tracker_.valid = false;
  Run(p, 0.0, 50);
  sensors::ObservationFrame f;
  p.Assemble(0.05, &f);
  EXPECT_NE(f.status[sensors::kTrajectory].faults & sensors::kFaultStale, 0u);
  tracker_.valid = true;
  tracker_.pose.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  Run(p, 0.05, 5);
  p.Assemble(0.055, &f);
  EXPECT_EQ(f.status[sensors::kTrajectory].faults & sensors::kFaultStale, 0u);
}

}  // namespace
}  // namespace omniumi::runtime
