#pragma once
// The gripper as a robot program wires it: the encoder read through the hardware-shared monitor
// (a reading it does not pass is not used: the last good one holds), the position loop towards
// the commanded width (or the scene's width cycle until one is commanded), and the current
// write, as scheduler tasks at the gripper's rate.

#include <optional>
#include <vector>

#include "control/gripper_position.h"
#include "hal/devices.h"
#include "runtime/scheduler.h"
#include "sensors/gripper_monitor.h"

namespace omniumi::runtime {
struct ControlLog;
}  // namespace omniumi::runtime

namespace omniumi::runtime {

class GripperStack {
 public:
  struct Spec {
    control::GripperPositionController::Spec controller;
    double rate_hz = 1000.0;
    double width_open = 0.0;            // m, finger opening at motor angle 0
    double r_g = 0.0;                   // m of width per motor radian
    std::vector<double> width_cycle_m;  // widths held in turn until SetWidth (not empty)
    double cycle_period_s = 1.0;
    sensors::GripperMonitor::Spec monitor;
  };
  GripperStack(hal::Gripper* gripper, const Spec& spec);

  // "gripper.read" (read), "gripper.position" (update), "gripper.write" (write).
  void Register(Scheduler* scheduler);
  // The width to hold from now on (replaces the cycle).
  void SetWidth(double width);
  // When set, every raw reading, written current and width command is appended (recording).
  void SetLog(ControlLog* log) { log_ = log; }
  // The encoder monitor's thresholds (before the first tick).
  void SetMonitor(const sensors::GripperMonitor::Spec& spec) {
    monitor_ = sensors::GripperMonitor(spec);
  }
  // The encoder reading the position loop uses: the last one the monitor passed.
  [[nodiscard]] const hal::GripperState& state() const { return state_; }
  [[nodiscard]] const hal::GripperCommand& command() const { return command_; }

 private:
  hal::Gripper* gripper_;
  Spec spec_;
  control::GripperPositionController controller_;
  sensors::GripperMonitor monitor_;
  hal::GripperState state_, raw_;
  hal::GripperCommand command_;
  std::optional<double> width_;
  Scheduler* scheduler_ = nullptr;
  ControlLog* log_ = nullptr;
};

}  // namespace omniumi::runtime
