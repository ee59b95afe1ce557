#pragma once
// Hybrid impedance execution (paper eqs. kx_main, joint_gains_main, tau_fb_main, ik_main): the
// Cartesian virtual target and stiffness are kept as the interaction-level representation and
// executed through joint-space impedance:
//   K_x = diag(K_p, K_R),  D_x = diag(D_p, D_R)
//   K_q^(p) = J^T K_x J + K_q,   K_q^(d) = J^T D_x J + K_qd
//   q_d = q + DLS-IK step towards T_vt,   qd_d = J^+ v_target (feed-forward, 0 if none)
//   tau = K_q^(p) (q_d - q) + K_q^(d) (qd_d - qd) + C(q, qd) qd + g(q)
// with C and g from the URDF model, clamped to torque limits and a torque-rate limit.
// D_p, D_R default to 2 zeta sqrt(K) (unit-mass convention of franka_ros). Allocation- and
// exception-free Update(); a non-finite state or target holds the last command and faults.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/gain_checks.h"
#include "control/ik.h"
#include "control/kinematics.h"
#include "control/robot_model.h"
#include "control/virtual_target.h"
#include "core/status.h"
#include "hal/types.h"

namespace omniumi::control {

class HybridImpedanceController {
 public:
  struct Spec {
    Eigen::Vector3d rot_stiffness{60.0, 60.0, 60.0};  // K_R, N m/rad
    double damping_ratio = 1.0;                       // zeta for D_p and D_R
    Eigen::VectorXd joint_stiffness;                  // K_q, N m/rad, dim nq (empty: 0)
    Eigen::VectorXd joint_damping;                    // K_qd, N m s/rad, dim nq (empty: 0)
    Eigen::VectorXd tau_limit;                        // N m, dim nq (empty: URDF effort)
    double tau_rate_limit = 1000.0;                   // N m/s per joint, <= 0 disables
    DlsIk::Spec ik;
    bool coriolis_compensation = true;
    double hold_stiffness = 1000.0;  // N/m: before the first target, hold the current pose
  };
  // Throws core::UserError on bad sizes or negative/non-finite gains.
  HybridImpedanceController(const RobotModel& model, Spec spec);

  // Target pose and translational stiffness (e.g. from ComputeVirtualTarget), and an optional
  // feed-forward twist [v; w] of the target in the base frame.
  core::Status SetTarget(const Eigen::Isometry3d& pose, const Eigen::Vector3d& stiffness,
                         const core::Vector6d& twist = core::Vector6d::Zero());
  core::Status SetTarget(const VirtualTarget& vt) { return SetTarget(vt.pose, vt.stiffness); }

  core::Status Update(double t, const hal::ArmState& state, hal::ArmCommand* command);

  [[nodiscard]] bool faulted() const { return faulted_; }
  [[nodiscard]] const Eigen::VectorXd& q_desired() const { return q_d_; }
  [[nodiscard]] const core::Vector6d& pose_error() const { return xi_; }

 private:
  const RobotModel& model_;
  Spec spec_;
  DlsIk ik_;
  KinematicsData dyn_;
  Eigen::Isometry3d target_ = Eigen::Isometry3d::Identity();
  core::Vector6d twist_ = core::Vector6d::Zero(), xi_ = core::Vector6d::Zero();
  Eigen::Matrix<double, 6, 1> kx_ = Eigen::Matrix<double, 6, 1>::Zero(), dx_ = kx_;
  Eigen::MatrixXd kp_q_, kd_q_, jt_k_;
  Eigen::VectorXd err_, q_d_, qd_d_, tau_;
  TorqueOutput out_;
  bool has_target_ = false, faulted_ = false;
};

}  // namespace omniumi::control
