#include "control/bilateral_gripper.h"

#include <algorithm>
#include <cmath>

namespace omniumi::control {

BilateralGripper::BilateralGripper(const Spec& spec)
    : spec_(spec), filter_({spec.filter_hz, spec.rate_hz}) {
  const bool ok = std::isfinite(spec.kp + spec.kd + spec.b + spec.delta + spec.a + spec.b_l) &&
                  spec.kp >= 0 && spec.kd >= 0 && spec.b > 0 && spec.a > 0 && spec.b_l >= 0 &&
                  spec.k_tau_slave > 0 && spec.k_tau_master > 0 && spec.max_current_slave > 0 &&
                  spec.max_current_master > 0;
  if (!ok) {
    throw core::UserError(
        "bilateral gripper: kp, kd, b_l must be >= 0; b, a, k_tau_*, max_current_* > 0 (finite)");
  }
}

core::Status BilateralGripper::Update(double /*t*/, const hal::GripperState& master,
                                      const hal::GripperState& slave,
                                      hal::GripperCommand* master_cmd,
                                      hal::GripperCommand* slave_cmd) {
  const bool finite = std::isfinite(master.motor_angle) && std::isfinite(master.motor_velocity) &&
                      std::isfinite(slave.motor_angle) && std::isfinite(slave.motor_velocity) &&
                      std::isfinite(slave.motor_current);
  if (!finite) {
    faulted_ = true;
    *master_cmd = last_master_;
    *slave_cmd = last_slave_;
    return {core::StatusCode::kFault, "bilateral gripper: non-finite state, holding commands"};
  }
  tau_s_ = spec_.kp * (spec_.b * master.motor_angle - slave.motor_angle - spec_.delta) +
           spec_.kd * (spec_.b * master.motor_velocity - slave.motor_velocity);
  sensors::ButterworthLowPass<1>::Vec y;
  (void)filter_.Update(
      sensors::ButterworthLowPass<1>::Vec::Constant(spec_.k_tau_slave * slave.motor_current), &y);
  tau_s_filt_ = y[0];
  tau_m_ = -tau_s_filt_ / spec_.a + spec_.b_l * master.motor_velocity;
  slave_cmd->motor_current =
      std::clamp(tau_s_ / spec_.k_tau_slave, -spec_.max_current_slave, spec_.max_current_slave);
  master_cmd->motor_current =
      std::clamp(tau_m_ / spec_.k_tau_master, -spec_.max_current_master, spec_.max_current_master);
  last_master_ = *master_cmd;
  last_slave_ = *slave_cmd;
  return core::Status::Ok();
}

}  // namespace omniumi::control
