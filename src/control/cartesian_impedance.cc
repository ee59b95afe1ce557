#include "control/cartesian_impedance.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "control/gain_checks.h"

namespace omniumi::control {

CartesianImpedanceController::CartesianImpedanceController(const RobotModel& model, Spec spec)
    : model_(model), spec_(std::move(spec)), kin_(model) {
  const char* who = "cartesian impedance";
  const int n = model.nq();
  CheckGains(who, "stiffness", spec_.stiffness, 3);
  CheckGains(who, "rot_stiffness", spec_.rot_stiffness, 3);
  CheckGains(who, "nullspace_stiffness", Eigen::VectorXd::Constant(1, spec_.nullspace_stiffness),
             1);
  if (!(spec_.filter_alpha > 0.0 && spec_.filter_alpha <= 1.0) || !(spec_.pinv_damping > 0.0) ||
      !(spec_.damping_ratio >= 0.0)) {
    throw core::UserError(
        "cartesian impedance: filter_alpha in (0, 1], pinv_damping > 0, damping_ratio >= 0");
  }
  if (spec_.q_nullspace.size() != 0 && spec_.q_nullspace.size() != n) {
    throw core::UserError("cartesian impedance: 'q_nullspace' must have " + std::to_string(n) +
                          " entries");
  }
  spec_.tau_limit = ResolveTorqueLimits(who, spec_.tau_limit, model);
  k_target_ = k_filtered_ = spec_.stiffness;
  nullspace_.setZero(n, n);
  jt_pinv_.setZero(6, n);
  q_ns_ = spec_.q_nullspace.size() ? spec_.q_nullspace : Eigen::VectorXd::Zero(n);
  tau_.setZero(n);
  tau_ns_.setZero(n);
  out_.Init(n);
  buf_.setZero(n);
}

core::Status CartesianImpedanceController::SetTarget(const Eigen::Isometry3d& pose,
                                                     const Eigen::Vector3d& stiffness) {
  if (!pose.matrix().allFinite() || !stiffness.allFinite() || (stiffness.array() < 0).any()) {
    faulted_ = true;
    return {core::StatusCode::kFault, "cartesian impedance: non-finite target refused"};
  }
  target_ = pose;
  k_target_ = stiffness;
  has_target_ = true;
  return core::Status::Ok();
}

core::Status CartesianImpedanceController::Update(double t, const hal::ArmState& state,
                                                  hal::ArmCommand* command) {
  const Eigen::Index n = model_.nq();
  const ArmInputs inputs = CheckArmInputs(state, *command, n, t);
  if (inputs == ArmInputs::kBadSize)
    return {core::StatusCode::kInvalidArgument, "cartesian impedance: size mismatch"};
  if (inputs == ArmInputs::kNonFinite) {
    faulted_ = true;
    out_.Hold(command);
    return {core::StatusCode::kFault,
            "cartesian impedance: non-finite state, holding last command"};
  }
  ForwardKinematics(model_, kin_, state.q);
  const Matrix6Xd& J = TipJacobian(model_, kin_);
  if (!initialised_) {
    filtered_ = kin_.tip_pose;
    if (!has_target_) target_ = filtered_;
    if (spec_.q_nullspace.size() == 0) q_ns_ = state.q;
    initialised_ = true;
  }
  // First-order target filter.
  const double a = spec_.filter_alpha;
  filtered_.translation() += a * (target_.translation() - filtered_.translation());
  const Eigen::Quaterniond qf(filtered_.linear()), qt(target_.linear());
  filtered_.linear() = qf.slerp(a, qt).toRotationMatrix();
  k_filtered_ += a * (k_target_ - k_filtered_);

  // Error: position, and orientation from the quaternion difference (franka's formulation).
  const Eigen::Quaterniond q(kin_.tip_pose.linear());
  Eigen::Quaterniond qd(filtered_.linear());
  if (qd.coeffs().dot(q.coeffs()) < 0.0) qd.coeffs() = -qd.coeffs();
  const Eigen::Quaterniond err = q.inverse() * qd;
  e_.head<3>() = kin_.tip_pose.translation() - filtered_.translation();
  e_.tail<3>() = -(kin_.tip_pose.linear() * err.vec());

  Eigen::Matrix<double, 6, 1> k, d;
  k << k_filtered_, spec_.rot_stiffness;
  d = 2.0 * spec_.damping_ratio * k.cwiseSqrt();
  Eigen::Matrix<double, 6, 1> v;
  v.noalias() = J * state.qd;
  f_ = -k.cwiseProduct(e_) - d.cwiseProduct(v);
  tau_.noalias() = J.transpose() * f_;

  // Null space: N = I - J^T (J J^T + l^2)^-1 J.
  Eigen::Matrix<double, 6, 6> A;
  A.noalias() = J * J.transpose();
  A.diagonal().array() += spec_.pinv_damping * spec_.pinv_damping;
  jt_pinv_ = A.ldlt().solve(J);
  nullspace_.noalias() = -J.transpose() * jt_pinv_;
  nullspace_.diagonal().array() += 1.0;
  buf_ = spec_.nullspace_stiffness * (q_ns_ - state.q) -
         2.0 * std::sqrt(spec_.nullspace_stiffness) * state.qd;
  tau_ns_.noalias() = nullspace_ * buf_;
  tau_ += tau_ns_;
  tau_ += Rnea(model_, kin_, state.q, state.qd, kin_.zeros);
  out_.Commit(t, spec_.tau_limit, spec_.tau_rate_limit, &tau_, command);
  return core::Status::Ok();
}

}  // namespace omniumi::control
