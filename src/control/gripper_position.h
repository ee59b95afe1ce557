#pragma once
// Position loop of a current-controlled gripper motor: PD on the motor angle (rad, positive
// closing) producing a current command, clamped to the driver's current limit. This is the
// stand-alone gripper mode; the bilateral master-slave law builds on the same motor interface.

#include "core/status.h"
#include "hal/types.h"

namespace omniumi::control {

class GripperPositionController {
 public:
  struct Spec {
    double kp = 0.5;           // N m/rad
    double kd = 0.02;          // N m s/rad
    double k_tau = 0.2;        // N m/A, motor torque constant at the output
    double max_current = 2.5;  // A
  };
  explicit GripperPositionController(const Spec& spec);  // throws core::UserError on bad spec

  void SetTarget(double motor_angle) { target_ = motor_angle; }
  [[nodiscard]] double target() const { return target_; }
  core::Status Update(double t, const hal::GripperState& state, hal::GripperCommand* command);
  [[nodiscard]] bool faulted() const { return faulted_; }

 private:
  Spec spec_;
  double target_ = 0.0;
  double last_current_ = 0.0;
  bool faulted_ = false;
};

}  // namespace omniumi::control
