#pragma once
// Bilateral master-slave gripper (paper eqs. slave_torque_main_revised,
// master_torque_main_revised):
//   slave:  tau_s = K_p (b theta_m - theta_s - delta) + K_d (b thetadot_m - thetadot_s)
//   master: tau_m = -(1/a) tilde_tau_s + B_l thetadot_m
// theta: motor angles (rad, positive closing) as hal::GripperState reports them; tilde_tau_s is
// the measured slave motor torque (k_tau_s * measured current) low-pass filtered. B_l offsets
// part of the master's viscous drag (it must stay below the master's own damping for
// stability). Torques become current commands through each motor's k_tau, clamped to the
// drivers' current limits. Allocation- and exception-free Update().

#include "core/status.h"
#include "hal/types.h"
#include "sensors/low_pass_filter.h"

namespace omniumi::control {

class BilateralGripper {
 public:
  struct Spec {
    double kp = 0.5;          // N m/rad (slave motor)
    double kd = 0.01;         // N m s/rad
    double b = 10.0;          // slave rad per master rad
    double delta = 0.0;       // rad, installation offset
    double a = 5.0;           // reflected torque scale (master feels tau_s / a)
    double b_l = 0.0;         // N m s/rad, master local velocity feedback
    double filter_hz = 30.0;  // cut-off of the slave torque filter
    double rate_hz = 1000.0;  // update rate (for the filter)
    double k_tau_slave = 0.2, k_tau_master = 0.05;             // N m/A
    double max_current_slave = 2.5, max_current_master = 6.0;  // A
  };
  explicit BilateralGripper(const Spec& spec);  // throws core::UserError on bad parameters

  core::Status Update(double t, const hal::GripperState& master, const hal::GripperState& slave,
                      hal::GripperCommand* master_cmd, hal::GripperCommand* slave_cmd);

  [[nodiscard]] double slave_torque() const { return tau_s_; }                // commanded
  [[nodiscard]] double filtered_slave_torque() const { return tau_s_filt_; }  // measured, filtered
  [[nodiscard]] double master_torque() const { return tau_m_; }
  [[nodiscard]] bool faulted() const { return faulted_; }
  [[nodiscard]] const Spec& spec() const { return spec_; }

 private:
  Spec spec_;
  sensors::ButterworthLowPass<1> filter_;
  double tau_s_ = 0.0, tau_s_filt_ = 0.0, tau_m_ = 0.0;
  hal::GripperCommand last_master_, last_slave_;
  bool faulted_ = false;
};

}  // namespace omniumi::control
