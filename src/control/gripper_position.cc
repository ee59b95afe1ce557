#include "control/gripper_position.h"

#include <algorithm>
#include <cmath>

namespace omniumi::control {

GripperPositionController::GripperPositionController(const Spec& spec) : spec_(spec) {
  if (!(spec.kp >= 0.0) || !(spec.kd >= 0.0) || !(spec.k_tau > 0.0) || !(spec.max_current > 0.0) ||
      !std::isfinite(spec.kp + spec.kd + spec.k_tau + spec.max_current)) {
    throw core::UserError(
        "gripper position controller: kp, kd must be >= 0 and k_tau, max_current > 0");
  }
}

core::Status GripperPositionController::Update(double /*t*/, const hal::GripperState& state,
                                               hal::GripperCommand* command) {
  if (!std::isfinite(state.motor_angle) || !std::isfinite(state.motor_velocity) ||
      !std::isfinite(target_)) {
    faulted_ = true;
    command->motor_current = last_current_;
    return {core::StatusCode::kFault, "gripper: non-finite state or target, holding command"};
  }
  const double tau = spec_.kp * (target_ - state.motor_angle) - spec_.kd * state.motor_velocity;
  last_current_ = std::clamp(tau / spec_.k_tau, -spec_.max_current, spec_.max_current);
  command->motor_current = last_current_;
  return core::Status::Ok();
}

}  // namespace omniumi::control
