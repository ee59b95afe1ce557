#pragma once
// Internal grasp force from the gripper motor current (paper eq. internal_force_estimation):
//   tau_g = k_tau i,   F_int = tau_g / r_g
// optionally with gearbox friction compensation (Coulomb + viscous, at the motor side, while the
// motor moves) and a low-pass filter. r_g is the effective meshing radius: width closes by r_g
// per motor radian and each pad pushes with F = tau / r_g. Allocation-free Update().

#include "core/status.h"
#include "sensors/low_pass_filter.h"

namespace omniumi::sensors {

class GraspForceEstimator {
 public:
  struct Spec {
    double k_tau = 0.2;   // N m/A
    double r_g = 0.0125;  // m
    bool friction_compensation = false;
    double coulomb_Nm = 0.0;          // N m at the motor (gearbox Coulomb friction)
    double viscous_Nms = 0.0;         // N m s/rad
    double velocity_deadband = 0.05;  // rad/s: below, the motor is static and friction unknown
    double cutoff_hz = 30.0;
    double rate_hz = 1000.0;
  };
  explicit GraspForceEstimator(const Spec& spec);  // throws core::UserError on bad values
  // Returns the filtered F_int (N); non-finite input holds the last value.
  core::Status Update(double motor_current, double motor_velocity, double* force);
  // The unfiltered formula, for checks: k_tau i / r_g.
  [[nodiscard]] const Spec& spec() const { return spec_; }
  [[nodiscard]] double Raw(double motor_current) const {
    return spec_.k_tau * motor_current / spec_.r_g;
  }

 private:
  Spec spec_;
  ButterworthLowPass<1> filter_;
  double last_ = 0.0;
};

}  // namespace omniumi::sensors
