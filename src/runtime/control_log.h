#pragma once
// What the control stacks read, were told and wrote, tick by tick (a dataset's raw/ group keeps
// it), and the settings they ran with: enough to rebuild the stacks and replay a recorded
// episode through them on hal's replay drivers, with no plant, and compare every command.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "control/virtual_target.h"
#include "hal/types.h"
#include "runtime/arm_stack.h"
#include "runtime/gripper_stack.h"

namespace omniumi::runtime {

// One action as the executor took it, before the scheduler's tick `tick` (at time t): the TCP
// pose and the predicted force in the start frame for the end of the period.
struct ExecutorCommand {
  long tick = 0;
  double t = 0.0;
  Eigen::Isometry3d T_start_goal = Eigen::Isometry3d::Identity();
  Eigen::Vector3d f_start = Eigen::Vector3d::Zero();
};
// A gripper width commanded before the scheduler's tick `tick`.
struct WidthCommand {
  long tick = 0;
  double width = 0.0;
};

struct ControlLog {
  std::vector<hal::ArmState> arm;          // every arm.read, as the driver reported it
  std::vector<Eigen::VectorXd> arm_tau;    // every arm.write's joint torques (N m)
  std::vector<hal::GripperState> gripper;  // every gripper.read (the position loop's), as reported
  std::vector<double> gripper_current;     // every gripper.write's motor current (A)
  bool started = false;                    // the executor was started, at T_base_start,
  long start_tick = -1;                    // before this tick
  Eigen::Isometry3d T_base_start = Eigen::Isometry3d::Identity();
  std::vector<ExecutorCommand> commands;
  std::vector<WidthCommand> widths;
};

// The settings the stacks ran with.
struct ControlSpec {
  std::string urdf, base_link, tip_link;  // the arm's chain (URDF path as the robot loads it)
  ArmStack::Spec arm;
  GripperStack::Spec gripper;
  control::StiffnessSchedule::Spec schedule;
  double period_s = 0.1;           // control period of each action
  double target_rate_hz = 1000.0;  // the executor's target updates
};

// Every field, doubles at full precision (a round trip is exact). FromJson: core::UserError
// naming a missing or mistyped field.
std::string ControlSpecToJson(const ControlSpec& spec);
ControlSpec ControlSpecFromJson(const std::string& text);

}  // namespace omniumi::runtime
