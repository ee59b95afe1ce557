#pragma once
// Replays a recorded episode through the robot's control stacks with no plant: hal's replay
// drivers play the recorded arm and gripper readings, the executor gets the recorded actions
// and width commands before the ticks they came before, and the stacks' commands are compared
// with the recorded ones bit for bit. This is the proof that the twin runs the robot's code.

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/control_log.h"

namespace omniumi::runtime {

struct ControlReplayResult {
  long ticks = 0;
  long arm_commands = 0, gripper_commands = 0;        // compared
  long arm_mismatches = 0, gripper_mismatches = 0;    // not bit-identical
  long first_mismatch_tick = -1;                      // -1: none
  double max_arm_diff = 0.0, max_gripper_diff = 0.0;  // N m, A
  std::vector<Eigen::VectorXd> arm_tau;               // replayed, per tick
  std::vector<double> gripper_current;                // replayed, per tick
};

// core::UserError when the log cannot be replayed (sizes that do not match, no arm readings,
// a URDF that does not load).
ControlReplayResult ReplayControl(const ControlLog& log, const ControlSpec& spec);

}  // namespace omniumi::runtime
