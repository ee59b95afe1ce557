#include "control/gain_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/status.h"

namespace omniumi::control {

void CheckGains(const char* who, const char* field, const Eigen::VectorXd& v, Eigen::Index n) {
  if (v.size() != n) {
    throw core::UserError(std::string(who) + ": '" + field + "' has " + std::to_string(v.size()) +
                          " entries, expected " + std::to_string(n));
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || v[i] < 0.0) {
      throw core::UserError(std::string(who) + ": '" + field + "[" + std::to_string(i) +
                            "]' must be finite and >= 0, got " + std::to_string(v[i]));
    }
  }
}

Eigen::VectorXd ResolveTorqueLimits(const char* who, const Eigen::VectorXd& limits,
                                    const RobotModel& model) {
  Eigen::VectorXd out = limits.size() == 0 ? model.effort_limit() : limits;
  if (limits.size() != 0) CheckGains(who, "tau_limit", limits, model.nq());
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    if (!(out[i] > 0.0)) out[i] = std::numeric_limits<double>::infinity();
  }
  return out;
}

void ClampTorques(const Eigen::VectorXd& limit, double rate, double dt,
                  const Eigen::VectorXd& tau_prev, Eigen::VectorXd* tau) {
  for (Eigen::Index i = 0; i < tau->size(); ++i) {
    double v = std::clamp((*tau)[i], -limit[i], limit[i]);
    if (rate > 0.0 && dt >= 0.0) {
      const double step = rate * dt;
      v = std::clamp(v, tau_prev[i] - step, tau_prev[i] + step);
    }
    (*tau)[i] = v;
  }
}

ArmInputs CheckArmInputs(const hal::ArmState& state, const hal::ArmCommand& command, Eigen::Index n,
                         double t) {
  if (state.q.size() != n || state.qd.size() != n || command.tau.size() != n) {
    return ArmInputs::kBadSize;
  }
  if (!state.q.allFinite() || !state.qd.allFinite() || !std::isfinite(t))
    return ArmInputs::kNonFinite;
  return ArmInputs::kOk;
}

void TorqueOutput::Commit(double t, const Eigen::VectorXd& limit, double rate, Eigen::VectorXd* tau,
                          hal::ArmCommand* command) {
  ClampTorques(limit, rate, has_prev_ ? std::max(t - t_prev_, 0.0) : -1.0, prev_, tau);
  command->tau = *tau;
  prev_ = *tau;
  t_prev_ = t;
  has_prev_ = true;
}

}  // namespace omniumi::control
