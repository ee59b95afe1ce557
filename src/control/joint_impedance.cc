#include "control/joint_impedance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace omniumi::control {
namespace {

void CheckVector(const Eigen::VectorXd& v, int n, const char* field, bool allow_empty) {
  if (allow_empty && v.size() == 0) return;
  if (v.size() != n) {
    throw core::UserError(std::string("joint impedance: '") + field + "' has " +
                          std::to_string(v.size()) + " entries, the arm has " + std::to_string(n) +
                          " joints");
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || v[i] < 0.0) {
      throw core::UserError(std::string("joint impedance: '") + field + "[" + std::to_string(i) +
                            "]' must be finite and >= 0, got " + std::to_string(v[i]));
    }
  }
}

}  // namespace

JointImpedanceController::JointImpedanceController(const RobotModel& model, Spec spec)
    : model_(model), spec_(std::move(spec)), data_(model) {
  const int n = model.nq();
  CheckVector(spec_.stiffness, n, "stiffness", false);
  CheckVector(spec_.damping, n, "damping", false);
  CheckVector(spec_.tau_limit, n, "tau_limit", true);
  if (spec_.tau_limit.size() == 0) spec_.tau_limit = model.effort_limit();
  for (int i = 0; i < n; ++i) {
    if (!(spec_.tau_limit[i] > 0.0)) spec_.tau_limit[i] = std::numeric_limits<double>::infinity();
  }
  q_des_.setZero(n);
  qd_des_.setZero(n);
  tau_.setZero(n);
  tau_prev_.setZero(n);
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
  if (state.q.size() != q_des_.size() || state.qd.size() != q_des_.size() ||
      command->tau.size() != q_des_.size()) {
    return {core::StatusCode::kInvalidArgument, "joint impedance: state/command size mismatch"};
  }
  if (!state.q.allFinite() || !state.qd.allFinite() || !std::isfinite(t)) {
    faulted_ = true;
    command->tau = tau_prev_;
    return {core::StatusCode::kFault, "joint impedance: non-finite state, holding last command"};
  }
  tau_.noalias() = spec_.stiffness.cwiseProduct(q_des_ - state.q);
  tau_.noalias() += spec_.damping.cwiseProduct(qd_des_ - state.qd);
  if (spec_.coriolis_compensation) {
    tau_ += Rnea(model_, data_, state.q, state.qd, data_.zeros);
  } else if (spec_.gravity_compensation) {
    tau_ += GravityTorques(model_, data_, state.q);
  }
  tau_ = tau_.cwiseMax(-spec_.tau_limit).cwiseMin(spec_.tau_limit);
  if (spec_.tau_rate_limit > 0.0 && has_prev_) {
    const double step = spec_.tau_rate_limit * std::max(t - t_prev_, 0.0);
    tau_ = tau_.array().max(tau_prev_.array() - step).min(tau_prev_.array() + step).matrix();
  }
  command->tau = tau_;
  tau_prev_ = tau_;
  t_prev_ = t;
  has_prev_ = true;
  return core::Status::Ok();
}

}  // namespace omniumi::control
