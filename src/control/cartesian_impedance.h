#pragma once
// Cartesian impedance in the manner of franka_ros's cartesian_impedance_example_controller:
//   tau = J^T (-K e - D J qd) + N (K_ns (q_ns - q) - D_ns qd) + C(q, qd) qd + g(q)
// e = [p - p_d; orientation error from the quaternion difference, in the base frame],
// D = 2 zeta sqrt(K), N = I - J^T (J J^T + lambda^2 I)^-1 J (null-space projector),
// targets filtered first-order (p_d <- p_d + alpha (p_target - p_d), slerp for the rotation)
// and a torque-rate limit. franka's own gravity compensation is replaced by g(q) from the URDF.
// The damped projector leaks posture torque into the task space in proportion to lambda^2:
// with lambda = 0.05 an 8 N push on a table delivered only 3.6 N (the posture spring pulling the
// moved arm back); lambda = 1e-3 delivers 7.9 N. N stays bounded (eigenvalues in [0, 1]) for any
// lambda, so a small value is safe near singularities.
// Allocation- and exception-free Update().

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/gain_checks.h"
#include "control/kinematics.h"
#include "control/robot_model.h"
#include "core/rotation.h"
#include "core/status.h"
#include "hal/types.h"

namespace omniumi::control {

class CartesianImpedanceController {
 public:
  struct Spec {
    Eigen::Vector3d stiffness{2000.0, 2000.0, 2000.0};  // N/m
    Eigen::Vector3d rot_stiffness{60.0, 60.0, 60.0};    // N m/rad
    double damping_ratio = 1.0;
    double nullspace_stiffness = 5.0;  // N m/rad
    Eigen::VectorXd q_nullspace;       // posture, dim nq (empty: first q)
    double filter_alpha = 0.005;       // per tick, franka's filter_params
    double pinv_damping = 1e-3;        // lambda of the null-space projector
    Eigen::VectorXd tau_limit;         // empty: URDF effort limits
    double tau_rate_limit = 1000.0;
  };
  CartesianImpedanceController(const RobotModel& model, Spec spec);

  // New target (base frame); the controller moves its filtered target towards it. The
  // translational stiffness may change per target (virtual-target schedules).
  core::Status SetTarget(const Eigen::Isometry3d& pose, const Eigen::Vector3d& stiffness);
  core::Status Update(double t, const hal::ArmState& state, hal::ArmCommand* command);
  [[nodiscard]] bool faulted() const { return faulted_; }
  [[nodiscard]] const Eigen::Isometry3d& filtered_target() const { return filtered_; }

 private:
  const RobotModel& model_;
  Spec spec_;
  KinematicsData kin_;
  Eigen::Isometry3d target_ = Eigen::Isometry3d::Identity(), filtered_ = target_;
  Eigen::Vector3d k_target_, k_filtered_;
  Eigen::Matrix<double, 6, 1> e_, f_;
  Eigen::MatrixXd nullspace_, jt_pinv_;
  Eigen::VectorXd q_ns_, tau_, tau_ns_, buf_;
  TorqueOutput out_;
  bool initialised_ = false, has_target_ = false, faulted_ = false;
};

}  // namespace omniumi::control
