#include "control/hybrid_impedance.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "control/gain_checks.h"

namespace omniumi::control {

HybridImpedanceController::HybridImpedanceController(const RobotModel& model, Spec spec)
    : model_(model), spec_(std::move(spec)), ik_(model, spec_.ik), dyn_(model) {
  const int n = model.nq();
  const char* who = "hybrid impedance";
  if (spec_.joint_stiffness.size() == 0) spec_.joint_stiffness.setZero(n);
  if (spec_.joint_damping.size() == 0) spec_.joint_damping.setZero(n);
  CheckGains(who, "joint_stiffness", spec_.joint_stiffness, n);
  CheckGains(who, "joint_damping", spec_.joint_damping, n);
  CheckGains(who, "rot_stiffness", spec_.rot_stiffness, 3);
  CheckGains(who, "damping_ratio", Eigen::VectorXd::Constant(1, spec_.damping_ratio), 1);
  spec_.tau_limit = ResolveTorqueLimits(who, spec_.tau_limit, model);
  if (!(spec_.hold_stiffness >= 0.0))
    throw core::UserError("hybrid impedance: hold_stiffness must be >= 0");
  jt_k_.setZero(n, 6);
  err_.setZero(n);
  kp_q_.setZero(n, n);
  kd_q_.setZero(n, n);
  q_d_.setZero(n);
  qd_d_.setZero(n);
  tau_.setZero(n);
  out_.Init(n);
  kx_.tail<3>() = spec_.rot_stiffness;
  dx_.tail<3>() = 2.0 * spec_.damping_ratio * spec_.rot_stiffness.cwiseSqrt();
}

core::Status HybridImpedanceController::SetTarget(const Eigen::Isometry3d& pose,
                                                  const Eigen::Vector3d& stiffness,
                                                  const core::Vector6d& twist) {
  if (!pose.matrix().allFinite() || !stiffness.allFinite() || !twist.allFinite() ||
      (stiffness.array() < 0.0).any()) {
    faulted_ = true;
    return {core::StatusCode::kFault, "hybrid impedance: non-finite target refused"};
  }
  target_ = pose;
  twist_ = twist;
  kx_.head<3>() = stiffness;
  dx_.head<3>() = 2.0 * spec_.damping_ratio * stiffness.cwiseSqrt();
  has_target_ = true;
  return core::Status::Ok();
}

core::Status HybridImpedanceController::Update(double t, const hal::ArmState& state,
                                               hal::ArmCommand* command) {
  const Eigen::Index n = model_.nq();
  const ArmInputs inputs = CheckArmInputs(state, *command, n, t);
  if (inputs == ArmInputs::kBadSize)
    return {core::StatusCode::kInvalidArgument, "hybrid impedance: state/command size mismatch"};
  if (inputs == ArmInputs::kNonFinite) {
    faulted_ = true;
    out_.Hold(command);
    return {core::StatusCode::kFault, "hybrid impedance: non-finite state, holding last command"};
  }
  if (!has_target_) {
    // No target yet: hold the current pose.
    ForwardKinematics(model_, dyn_, state.q);
    target_ = dyn_.tip_pose;
    kx_.head<3>().setConstant(spec_.hold_stiffness);
    dx_.head<3>() = 2.0 * spec_.damping_ratio * kx_.head<3>().cwiseSqrt();
    has_target_ = true;
  }
  xi_ = ik_.Step(state.q, target_, &q_d_);
  const Matrix6Xd& J = ik_.kinematics().jacobian;
  // Feed-forward joint velocity from the target twist: DLS pseudo-inverse.
  if (twist_.any()) {
    Eigen::Matrix<double, 6, 6> A;
    A.noalias() = J * J.transpose();
    A.diagonal().array() += spec_.ik.damping * spec_.ik.damping;
    const Eigen::Matrix<double, 6, 1> y = A.ldlt().solve(twist_);
    qd_d_.noalias() = J.transpose() * y;
  } else {
    qd_d_.setZero();
  }
  jt_k_.noalias() = J.transpose() * kx_.asDiagonal();
  kp_q_.noalias() = jt_k_ * J;
  kp_q_.diagonal() += spec_.joint_stiffness;
  jt_k_.noalias() = J.transpose() * dx_.asDiagonal();
  kd_q_.noalias() = jt_k_ * J;
  kd_q_.diagonal() += spec_.joint_damping;
  err_ = q_d_ - state.q;
  tau_.noalias() = kp_q_ * err_;
  err_ = qd_d_ - state.qd;
  tau_.noalias() += kd_q_ * err_;
  tau_ += spec_.coriolis_compensation ? Rnea(model_, dyn_, state.q, state.qd, dyn_.zeros)
                                      : GravityTorques(model_, dyn_, state.q);
  out_.Commit(t, spec_.tau_limit, spec_.tau_rate_limit, &tau_, command);
  return core::Status::Ok();
}

}  // namespace omniumi::control
