#include "control/ik.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "core/status.h"

namespace omniumi::control {

DlsIk::DlsIk(const RobotModel& model, const Spec& spec)
    : model_(model), spec_(spec), data_(model), rng_(spec.seed) {
  if (!(spec.damping > 0) || !(spec.max_step_pos > 0) || !(spec.max_step_rot > 0) ||
      spec.max_iterations < 1 || spec.restarts < 0 || !(spec.tol_pos > 0) || !(spec.tol_rot > 0) ||
      !(spec.limit_margin >= 0)) {
    throw core::UserError(
        "IK: damping, max_step_pos, max_step_rot, tol_pos, tol_rot must be > 0, "
        "max_iterations >= 1, limit_margin >= 0");
  }
  dq_.setZero(model.nq());
  q_iter_.setZero(model.nq());
}

const core::Vector6d& DlsIk::Step(const Eigen::VectorXd& q, const Eigen::Isometry3d& target,
                                  Eigen::VectorXd* q_d) {
  *q_d = q;
  if (!q.allFinite() || !target.matrix().allFinite()) {
    xi_.setConstant(std::numeric_limits<double>::quiet_NaN());
    return xi_;
  }
  ForwardKinematics(model_, data_, q);
  const Matrix6Xd& J = TipJacobian(model_, data_);
  xi_ = core::PoseError(target, data_.tip_pose);
  step_ = xi_;
  const double np = step_.head<3>().norm(), nr = step_.tail<3>().norm();
  if (np > spec_.max_step_pos) step_.head<3>() *= spec_.max_step_pos / np;
  if (nr > spec_.max_step_rot) step_.tail<3>() *= spec_.max_step_rot / nr;
  Eigen::Matrix<double, 6, 6> A;
  A.noalias() = J * J.transpose();
  A.diagonal().array() += spec_.damping * spec_.damping;
  const Eigen::Matrix<double, 6, 1> y = A.ldlt().solve(step_);
  dq_.noalias() = J.transpose() * y;
  for (int i = 0; i < model_.nq(); ++i) {
    double v = q[i] + dq_[i];
    const double lo = model_.q_lower()[i], hi = model_.q_upper()[i];
    if (std::isfinite(lo) && std::isfinite(hi)) {
      const double m = std::min(spec_.limit_margin, 0.25 * (hi - lo));
      v = std::clamp(v, lo + m, hi - m);
    }
    (*q_d)[i] = v;
  }
  return xi_;
}

bool DlsIk::Descend(const Eigen::Isometry3d& target, Eigen::VectorXd* q, double* cost) {
  for (int it = 0; it < spec_.max_iterations; ++it, ++iterations_) {
    const core::Vector6d& e = Step(q_iter_, target, q);
    if (!e.allFinite()) return false;
    *cost = e.head<3>().norm() / spec_.tol_pos + e.tail<3>().norm() / spec_.tol_rot;
    if (e.head<3>().norm() < spec_.tol_pos && e.tail<3>().norm() < spec_.tol_rot) {
      *q = q_iter_;
      return true;
    }
    q_iter_ = *q;
  }
  ForwardKinematics(model_, data_, q_iter_);
  const core::Vector6d e = core::PoseError(target, data_.tip_pose);
  *q = q_iter_;
  *cost = e.head<3>().norm() / spec_.tol_pos + e.tail<3>().norm() / spec_.tol_rot;
  return e.head<3>().norm() < spec_.tol_pos && e.tail<3>().norm() < spec_.tol_rot;
}

bool DlsIk::Solve(const Eigen::VectorXd& q0, const Eigen::Isometry3d& target, Eigen::VectorXd* q) {
  iterations_ = 0;
  restarts_used_ = 0;
  q_iter_ = q0;
  double cost = 0.0, best_cost = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best = q0;
  for (int attempt = 0; attempt <= spec_.restarts; ++attempt) {
    if (attempt > 0) {
      restarts_used_ = attempt;
      for (int i = 0; i < model_.nq(); ++i) {
        const double lo = std::isfinite(model_.q_lower()[i]) ? model_.q_lower()[i] : -3.14159;
        const double hi = std::isfinite(model_.q_upper()[i]) ? model_.q_upper()[i] : 3.14159;
        q_iter_[i] = rng_.Uniform(lo, hi);
      }
    }
    if (Descend(target, q, &cost)) return true;
    if (cost < best_cost) {
      best_cost = cost;
      best = *q;
    }
  }
  *q = best;
  return false;
}

}  // namespace omniumi::control
