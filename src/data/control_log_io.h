#pragma once
// The control stacks' log in a dataset's raw/ group (runtime/control_log.h): every arm reading
// and torque command, every gripper reading (the position loop's) and current command, the
// executor's actions and the width commands, with the stacks' settings as a JSON attribute.
// MuJoCo-free: a robot program or the replay test reads it with no simulator linked.

#include <string>
#include <vector>

#include "data/hdf5.h"
#include "runtime/control_log.h"

namespace omniumi::data {

// Gripper readings as one dataset per field under these names: raw/ keeps two streams of them,
// the sensing pipeline's (gripper_stamp, motor_*) and the gripper stack's (control_gripper_*).
struct GripperColumns {
  std::string stamp, angle, velocity, current, applied, width;
};
void WriteGripperColumns(const H5Group& g, const std::vector<hal::GripperState>& readings,
                         const GripperColumns& names);
// The readings WriteGripperColumns wrote. Each column must be 1-D and as long as the stamps, or
// core::UserError "<file>: <group>/<name>: shape does not match its stamps". Where the angle
// and applied-current columns are missing and `older_ok` is set (logs recorded before omniumi
// kept them) they read 0 and *complete (may be null) is false.
std::vector<hal::GripperState> ReadGripperColumns(const H5Group& g, const GripperColumns& names,
                                                  const std::string& file, bool older_ok = false,
                                                  bool* complete = nullptr);

void WriteControlLog(const H5Group& raw, const runtime::ControlLog& log,
                     const runtime::ControlSpec& spec);

struct ControlRecording {
  runtime::ControlLog log;
  runtime::ControlSpec spec;
};
// Whether demo `demo` of the file has a control log (datasets recorded before it had none).
bool HasControlLog(const std::string& path, int demo);
// core::UserError naming the file and what is missing or malformed.
ControlRecording LoadControlLog(const std::string& path, int demo);

}  // namespace omniumi::data
