#include "sensors/grasp_force.h"

#include <cmath>

namespace omniumi::sensors {

GraspForceEstimator::GraspForceEstimator(const Spec& spec)
    : spec_(spec), filter_({spec.cutoff_hz, spec.rate_hz}) {
  if (!(spec.k_tau > 0) || !(spec.r_g > 0) || !(spec.coulomb_Nm >= 0) || !(spec.viscous_Nms >= 0) ||
      !(spec.velocity_deadband >= 0)) {
    throw core::UserError("grasp force: k_tau, r_g must be > 0; friction terms >= 0");
  }
}

core::Status GraspForceEstimator::Update(double motor_current, double motor_velocity,
                                         double* force) {
  if (!std::isfinite(motor_current) || !std::isfinite(motor_velocity)) {
    *force = last_;
    return {core::StatusCode::kInvalidArgument, "grasp force: non-finite input"};
  }
  double tau = spec_.k_tau * motor_current;
  if (spec_.friction_compensation && std::abs(motor_velocity) > spec_.velocity_deadband) {
    // Closing (v > 0) the motor also overcomes friction: subtract it from the torque.
    tau -= std::copysign(spec_.coulomb_Nm, motor_velocity) + spec_.viscous_Nms * motor_velocity;
  }
  ButterworthLowPass<1>::Vec y;
  (void)filter_.Update(ButterworthLowPass<1>::Vec::Constant(tau / spec_.r_g), &y);
  last_ = y[0];
  *force = last_;
  return core::Status::Ok();
}

}  // namespace omniumi::sensors
