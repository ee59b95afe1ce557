// The proof that the twin runs the robot's code: an episode recorded by `omniumi record` (the
// twin: MuJoCo, the simulated devices) is replayed from its raw/ log through the runtime's
// stacks on hal's replay drivers, in this executable, which links no MuJoCo (the architecture
// test checks it). Every joint-torque and gripper-current command must come out bit for bit.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "data/control_log_io.h"
#include "runtime/replay.h"

namespace omniumi::runtime {
namespace {

std::string LogPath() {
  const char* p = std::getenv("OMNIUMI_CONTROL_LOG");
  return p != nullptr ? p : "";
}

class Replay : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = LogPath();
    if (path.empty()) GTEST_SKIP() << "OMNIUMI_CONTROL_LOG names no recorded dataset";
    rec_ = data::LoadControlLog(path, 0);
  }
  data::ControlRecording rec_;
};

TEST_F(Replay, ReproducesEveryRecordedCommandBitForBit) {
  const ControlReplayResult r = ReplayControl(rec_.log, rec_.spec);
  // A whole episode: settling, then the policy's actions.
  EXPECT_GT(r.ticks, 3000);
  EXPECT_GT(rec_.log.commands.size(), 20u);
  EXPECT_TRUE(rec_.log.started);
  EXPECT_EQ(r.arm_commands, r.ticks);
  EXPECT_EQ(r.gripper_commands, static_cast<long>(rec_.log.gripper_current.size()));
  EXPECT_EQ(r.arm_mismatches, 0) << "first at tick " << r.first_mismatch_tick << ", max diff "
                                 << r.max_arm_diff << " N m";
  EXPECT_EQ(r.gripper_mismatches, 0) << "max diff " << r.max_gripper_diff << " A";
  EXPECT_EQ(r.max_arm_diff, 0.0);
}

TEST_F(Replay, ADifferentInputGivesDifferentCommands) {
  // The check can fail: one action a millimetre off, or one arm reading a microradian off,
  // changes what the stacks command from then on.
  ASSERT_GT(rec_.log.commands.size(), 10u);
  ControlLog moved = rec_.log;
  moved.commands[10].T_start_goal.translation().x() += 1e-3;
  const ControlReplayResult a = ReplayControl(moved, rec_.spec);
  EXPECT_GT(a.arm_mismatches, 0);
  EXPECT_GE(a.first_mismatch_tick, moved.commands[10].tick);
  ControlLog nudged = rec_.log;
  nudged.arm[2000].q[3] += 1e-6;
  const ControlReplayResult b = ReplayControl(nudged, rec_.spec);
  EXPECT_EQ(b.first_mismatch_tick, 2000);
  // A gripper width command a millimetre off moves the gripper's current.
  ASSERT_FALSE(rec_.log.widths.empty());
  ControlLog wide = rec_.log;
  wide.widths.back().width += 1e-3;
  EXPECT_GT(ReplayControl(wide, rec_.spec).gripper_mismatches, 0);
}

TEST_F(Replay, RefusesALogWhoseStreamsDoNotMatch) {
  ControlLog cut = rec_.log;
  cut.arm_tau.pop_back();
  EXPECT_THROW(ReplayControl(cut, rec_.spec), core::UserError);
  ControlSpec admittance = rec_.spec;
  admittance.arm.controller = "admittance";
  EXPECT_THROW(ReplayControl(rec_.log, admittance), core::UserError);
}

TEST(ControlSpec, RoundTripsThroughJsonExactlyAndNamesAMissingField) {
  ControlSpec s;
  s.urdf = "/x/fr3.urdf";
  s.arm.home = Eigen::VectorXd::LinSpaced(7, 0.1, 0.7) / 3.0;
  s.arm.execution.hybrid.joint_damping = Eigen::VectorXd::Constant(7, 2.0 / 3.0);
  s.arm.tool.translation() = Eigen::Vector3d(0.0, 0.0, 0.1034);
  s.gripper.width_cycle_m = {0.076, 1.0 / 7.0};
  s.gripper.r_g = 0.0125;
  s.period_s = 0.1;
  const ControlSpec r = ControlSpecFromJson(ControlSpecToJson(s));
  EXPECT_EQ(r.urdf, s.urdf);
  EXPECT_EQ(r.arm.home, s.arm.home);  // bitwise
  EXPECT_EQ(r.arm.execution.hybrid.joint_damping, s.arm.execution.hybrid.joint_damping);
  EXPECT_TRUE(r.arm.tool.matrix() == s.arm.tool.matrix());
  EXPECT_EQ(r.gripper.width_cycle_m, s.gripper.width_cycle_m);
  EXPECT_EQ(ControlSpecToJson(r), ControlSpecToJson(s));
  std::string text = ControlSpecToJson(s);
  text.replace(text.find("\"period_s\""), 10, "\"period_x\"");
  try {
    (void)ControlSpecFromJson(text);
    FAIL() << "a missing field was accepted";
  } catch (const core::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("missing period_s"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)ControlSpecFromJson("{"), core::UserError);
  // A rate or period that could not run is refused, not replayed.
  std::string bad = ControlSpecToJson(s);
  bad.replace(bad.find("\"period_s\":0.1"), 14, "\"period_s\":-0");
  try {
    (void)ControlSpecFromJson(bad);
    FAIL() << "a negative period was accepted";
  } catch (const core::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("period_s: expected a positive number"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace omniumi::runtime
