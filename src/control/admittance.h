#pragma once
// Admittance execution path: a position-controlled arm driven through an admittance filter by
// the measured, compensated external wrench (translation):
//   M xdd + D xd + K (x - x_target) = f_ext     (per axis, base frame)
// f_ext uses the virtual-target sign convention (external force on the tool: a table pushing
// up is +z), so with x_target = p_vt = p_ref - K^-1 f the commanded pose settles at p_ref
// while pressing with f. The commanded pose (x, R_target) is executed by a stiff position loop:
// one DLS-IK step per tick plus joint PD with model gravity/Coriolis compensation, standing in
// for the position interface of an industrial arm. Allocation- and exception-free Update().

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/gain_checks.h"
#include "control/ik.h"
#include "control/kinematics.h"
#include "control/robot_model.h"
#include "core/status.h"
#include "hal/types.h"

namespace omniumi::control {

class AdmittanceController {
 public:
  struct Spec {
    Eigen::Vector3d mass{2.0, 2.0, 2.0};                // kg (virtual)
    Eigen::Vector3d damping{150.0, 150.0, 150.0};       // N s/m
    Eigen::Vector3d stiffness{1000.0, 1000.0, 1000.0};  // N/m (target stiffness; may change)
    Eigen::VectorXd position_kp;  // N m/rad, stiff position loop, dim nq (empty: 3000)
    Eigen::VectorXd position_kd;  // N m s/rad (empty: 2 sqrt(kp * 0.5 kg m^2))
    Eigen::VectorXd tau_limit;    // empty: URDF
    double tau_rate_limit = 5000.0;
    DlsIk::Spec ik;
  };
  AdmittanceController(const RobotModel& model, Spec spec);

  core::Status SetTarget(const Eigen::Isometry3d& pose, const Eigen::Vector3d& stiffness);
  // f_ext: compensated external force on the tool in the base frame (N).
  core::Status Update(double t, const hal::ArmState& state, const Eigen::Vector3d& f_ext,
                      hal::ArmCommand* command);
  [[nodiscard]] const Eigen::Isometry3d& commanded_pose() const { return cmd_pose_; }
  [[nodiscard]] bool faulted() const { return faulted_; }

 private:
  const RobotModel& model_;
  Spec spec_;
  DlsIk ik_;
  KinematicsData dyn_;
  Eigen::Isometry3d target_ = Eigen::Isometry3d::Identity(), cmd_pose_ = target_;
  Eigen::Vector3d k_, x_, xd_;
  Eigen::VectorXd q_d_, tau_;
  TorqueOutput out_;
  bool initialised_ = false, has_target_ = false, faulted_ = false;
};

}  // namespace omniumi::control
