#include "control/admittance.h"

#include <cmath>

#include "control/gain_checks.h"

namespace omniumi::control {

AdmittanceController::AdmittanceController(const RobotModel& model, Spec spec)
    : model_(model), spec_(std::move(spec)), ik_(model, spec_.ik), dyn_(model) {
  const char* who = "admittance";
  const int n = model.nq();
  CheckGains(who, "damping", spec_.damping, 3);
  CheckGains(who, "stiffness", spec_.stiffness, 3);
  if (!(spec_.mass.array() > 0.0).all() || !spec_.mass.allFinite()) {
    throw core::UserError("admittance: 'mass' entries must be finite and > 0");
  }
  if (spec_.position_kp.size() == 0) spec_.position_kp.setConstant(n, 3000.0);
  CheckGains(who, "position_kp", spec_.position_kp, n);
  if (spec_.position_kd.size() == 0)
    spec_.position_kd = 2.0 * (0.5 * spec_.position_kp.array()).sqrt();
  CheckGains(who, "position_kd", spec_.position_kd, n);
  spec_.tau_limit = ResolveTorqueLimits(who, spec_.tau_limit, model);
  k_ = spec_.stiffness;
  x_.setZero();
  xd_.setZero();
  q_d_.setZero(n);
  tau_.setZero(n);
  out_.Init(n);
}

core::Status AdmittanceController::SetTarget(const Eigen::Isometry3d& pose,
                                             const Eigen::Vector3d& stiffness) {
  if (!pose.matrix().allFinite() || !stiffness.allFinite() || (stiffness.array() < 0).any()) {
    faulted_ = true;
    return {core::StatusCode::kFault, "admittance: non-finite target refused"};
  }
  target_ = pose;
  k_ = stiffness;
  has_target_ = true;
  return core::Status::Ok();
}

core::Status AdmittanceController::Update(double t, const hal::ArmState& state,
                                          const Eigen::Vector3d& f_ext, hal::ArmCommand* command) {
  const Eigen::Index n = model_.nq();
  const ArmInputs inputs = CheckArmInputs(state, *command, n, t);
  if (inputs == ArmInputs::kBadSize)
    return {core::StatusCode::kInvalidArgument, "admittance: size mismatch"};
  if (inputs == ArmInputs::kNonFinite || !f_ext.allFinite()) {
    faulted_ = true;
    out_.Hold(command);
    return {core::StatusCode::kFault, "admittance: non-finite input, holding last command"};
  }
  if (!initialised_) {
    ForwardKinematics(model_, dyn_, state.q);
    cmd_pose_ = dyn_.tip_pose;
    x_ = cmd_pose_.translation();
    if (!has_target_) target_ = cmd_pose_;
    initialised_ = true;
  }
  const double dt = out_.Elapsed(t);
  // Semi-implicit Euler of the admittance dynamics.
  const Eigen::Vector3d acc =
      (f_ext - spec_.damping.cwiseProduct(xd_) - k_.cwiseProduct(x_ - target_.translation()))
          .cwiseQuotient(spec_.mass);
  xd_ += dt * acc;
  x_ += dt * xd_;
  cmd_pose_.linear() = target_.linear();
  cmd_pose_.translation() = x_;
  // Stiff position loop.
  (void)ik_.Step(state.q, cmd_pose_, &q_d_);
  tau_ = spec_.position_kp.cwiseProduct(q_d_ - state.q) - spec_.position_kd.cwiseProduct(state.qd);
  tau_ += Rnea(model_, dyn_, state.q, state.qd, dyn_.zeros);
  out_.Commit(t, spec_.tau_limit, spec_.tau_rate_limit, &tau_, command);
  return core::Status::Ok();
}

}  // namespace omniumi::control
