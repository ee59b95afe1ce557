#include "control/joint_impedance.h"

#include "control/gain_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace omniumi::control {

JointImpedanceController::JointImpedanceController(const RobotModel& model, Spec spec)
    : model_(model), spec_(std::move(spec)), data_(model) {
  const int n = model.nq();
  CheckGains("joint impedance", "stiffness", spec_.stiffness, n);
  CheckGains("joint impedance", "damping", spec_.damping, n);
  spec_.tau_limit = ResolveTorqueLimits("joint impedance", spec_.tau_limit, model);
  q_des_.setZero(n);
  qd_des_.setZero(n);
  tau_.setZero(n);
  out_.Init(n);
}

core::Status JointImpedanceController::SetTarget(const Eigen::VectorXd& q_des,
                                                 const Eigen::VectorXd& qd_des) {
  if (q_des.size() != q_des_.size() || qd_des.size() != qd_des_.size()) {
    return {core::StatusCode::kInvalidArgument, "joint impedance: target has the wrong size"};
  }
  if (!q_des.allFinite() || !qd_des.allFinite()) {
    faulted_ = true;
    return {core::StatusCode::kFault, "joint impedance: non-finite target refused"};
  }
  q_des_ = q_des;
  qd_des_ = qd_des;
  return core::Status::Ok();
}

core::Status JointImpedanceController::Update(double t, const hal::ArmState& state,
                                              hal::ArmCommand* command) {
  const ArmInputs inputs = CheckArmInputs(state, *command, q_des_.size(), t);
  if (inputs == ArmInputs::kBadSize) {
    return {core::StatusCode::kInvalidArgument, "joint impedance: state/command size mismatch"};
  }
  if (inputs == ArmInputs::kNonFinite) {
    faulted_ = true;
    out_.Hold(command);
    return {core::StatusCode::kFault, "joint impedance: non-finite state, holding last command"};
  }
  tau_.noalias() = spec_.stiffness.cwiseProduct(q_des_ - state.q);
  tau_.noalias() += spec_.damping.cwiseProduct(qd_des_ - state.qd);
  if (spec_.coriolis_compensation) {
    tau_ += Rnea(model_, data_, state.q, state.qd, data_.zeros);
  } else if (spec_.gravity_compensation) {
    tau_ += GravityTorques(model_, data_, state.q);
  }
  out_.Commit(t, spec_.tau_limit, spec_.tau_rate_limit, &tau_, command);
  return core::Status::Ok();
}

}  // namespace omniumi::control
