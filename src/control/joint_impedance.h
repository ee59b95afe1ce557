#pragma once
// Joint-space impedance with model-based gravity (and optionally Coriolis) compensation:
//   tau = K (q_d - q) + D (qd_d - qd) + g(q) [+ C(q, qd) qd]
// with g and C from the URDF model (never from the simulator), clamped to per-joint torque
// limits and a torque-rate limit. Spec is constant; Update() is allocation- and exception-free.

#include <Eigen/Core>

#include "control/gain_checks.h"
#include "control/kinematics.h"
#include "control/robot_model.h"
#include "core/status.h"
#include "hal/types.h"

namespace omniumi::control {

class JointImpedanceController {
 public:
  struct Spec {
    Eigen::VectorXd stiffness;       // N m/rad, dim nq
    Eigen::VectorXd damping;         // N m s/rad, dim nq
    Eigen::VectorXd tau_limit;       // N m, dim nq (empty: the URDF effort limits)
    double tau_rate_limit = 1000.0;  // N m/s per joint; <= 0 disables
    bool gravity_compensation = true;
    bool coriolis_compensation = false;
  };

  // Throws core::UserError when a vector has the wrong size or a gain is negative/non-finite.
  JointImpedanceController(const RobotModel& model, Spec spec);

  // Sets the joint target (dim nq each). Non-finite targets are refused (returns a fault status).
  core::Status SetTarget(const Eigen::VectorXd& q_des, const Eigen::VectorXd& qd_des);
  // One control tick at time t. On a non-finite state the last safe command is held, the fault
  // flag is raised and a kFault status returned.
  core::Status Update(double t, const hal::ArmState& state, hal::ArmCommand* command);

  [[nodiscard]] bool faulted() const { return faulted_; }
  [[nodiscard]] const Eigen::VectorXd& target() const { return q_des_; }

 private:
  const RobotModel& model_;
  Spec spec_;
  KinematicsData data_;
  Eigen::VectorXd q_des_, qd_des_, tau_;
  TorqueOutput out_;
  bool faulted_ = false;
};

}  // namespace omniumi::control
