#include "runtime/replay.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/status.h"
#include "hal/replay.h"
#include "runtime/executor.h"

namespace omniumi::runtime {

namespace {

bool BitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

ControlReplayResult ReplayControl(const ControlLog& log, const ControlSpec& spec) {
  const std::size_t n = log.arm.size();
  if (n == 0) throw core::UserError("control replay: the log has no arm readings");
  if (log.arm_tau.size() != n)
    throw core::UserError("control replay: " + std::to_string(n) + " arm readings but " +
                          std::to_string(log.arm_tau.size()) + " torque commands");
  if (log.gripper.size() != log.gripper_current.size())
    throw core::UserError("control replay: " + std::to_string(log.gripper.size()) +
                          " gripper readings but " + std::to_string(log.gripper_current.size()) +
                          " current commands");
  if (spec.arm.controller == "admittance")
    throw core::UserError(
        "control replay: the admittance path's F/T input is not in the log; replay covers the "
        "joint, hybrid and cartesian paths");
  control::RobotModel robot =
      control::RobotModel::FromUrdfFile(spec.urdf, spec.base_link, spec.tip_link);
  if (robot.nq() != static_cast<int>(log.arm.front().q.size()))
    throw core::UserError("control replay: the recorded arm has " +
                          std::to_string(log.arm.front().q.size()) + " joints, the URDF chain " +
                          std::to_string(robot.nq()));
  hal::ReplayArm arm(log.arm);
  hal::ReplayGripper gripper(log.gripper);

  // The same composition and task order as on the robot: the stacks' reads, the executor's
  // target, the controllers, the writes.
  Scheduler scheduler(1.0 / spec.arm.rate_hz);
  ArmStack arm_stack(&arm, &robot, spec.arm);
  GripperStack gripper_stack(&gripper, spec.gripper);
  TargetExecutor executor(spec.schedule, spec.period_s);
  arm_stack.Register(&scheduler);
  gripper_stack.Register(&scheduler);
  executor.Register(&scheduler, &arm_stack, spec.target_rate_hz);
  ControlLog out;
  arm_stack.SetLog(&out);
  gripper_stack.SetLog(&out);

  std::size_t next_cmd = 0, next_width = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto tick = static_cast<long>(k);
    while (next_width < log.widths.size() && log.widths[next_width].tick <= tick)
      gripper_stack.SetWidth(log.widths[next_width++].width);
    if (log.started && log.start_tick == tick) executor.Start(log.T_base_start);
    while (next_cmd < log.commands.size() && log.commands[next_cmd].tick <= tick) {
      const ExecutorCommand& c = log.commands[next_cmd++];
      executor.Command(c.t, c.T_start_goal, c.f_start);
    }
    scheduler.Tick(log.arm[k].stamp);
  }

  ControlReplayResult r;
  r.ticks = static_cast<long>(n);
  const auto mismatch = [&r](long tick) {
    if (r.first_mismatch_tick < 0) r.first_mismatch_tick = tick;
  };
  for (std::size_t k = 0; k < n && k < out.arm_tau.size(); ++k) {
    const Eigen::VectorXd& a = out.arm_tau[k];
    const Eigen::VectorXd& b = log.arm_tau[k];
    bool same = a.size() == b.size();
    for (Eigen::Index j = 0; same && j < a.size(); ++j) {
      same = BitEqual(a[j], b[j]);
    }
    if (a.size() == b.size())
      r.max_arm_diff = std::max(r.max_arm_diff, (a - b).cwiseAbs().maxCoeff());
    ++r.arm_commands;
    if (!same) {
      ++r.arm_mismatches;
      mismatch(static_cast<long>(k));
    }
  }
  for (std::size_t k = 0; k < out.gripper_current.size() && k < log.gripper_current.size(); ++k) {
    ++r.gripper_commands;
    r.max_gripper_diff =
        std::max(r.max_gripper_diff, std::abs(out.gripper_current[k] - log.gripper_current[k]));
    if (!BitEqual(out.gripper_current[k], log.gripper_current[k])) {
      ++r.gripper_mismatches;
      mismatch(static_cast<long>(k));
    }
  }
  r.arm_tau = std::move(out.arm_tau);
  r.gripper_current = std::move(out.gripper_current);
  return r;
}

}  // namespace omniumi::runtime
