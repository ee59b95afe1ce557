#pragma once
// Shared validation and limiting for the joint-torque controllers.

#include <algorithm>

#include <Eigen/Core>

#include "control/robot_model.h"
#include "hal/types.h"

namespace omniumi::control {

// Throws core::UserError "<who>: '<field>' ..." unless v has n finite entries >= 0.
void CheckGains(const char* who, const char* field, const Eigen::VectorXd& v, Eigen::Index n);

// Per-joint torque limits: `limits` if given (checked like gains, > 0), else the URDF effort
// limits; unlimited (inf) where neither says anything.
Eigen::VectorXd ResolveTorqueLimits(const char* who, const Eigen::VectorXd& limits,
                                    const RobotModel& model);

// Clamps tau to +-limit, then to within rate * dt of tau_prev (dt < 0: no previous command;
// rate <= 0: no rate limit). Allocation-free.
void ClampTorques(const Eigen::VectorXd& limit, double rate, double dt,
                  const Eigen::VectorXd& tau_prev, Eigen::VectorXd* tau);

// Whether a controller's inputs can be used: sizes (dim n) and finiteness of q, qd and t.
enum class ArmInputs { kOk, kBadSize, kNonFinite };
ArmInputs CheckArmInputs(const hal::ArmState& state, const hal::ArmCommand& command, Eigen::Index n,
                         double t);

// The output stage every arm controller shares: clamps a torque to the limits and the rate
// limit, writes it to the command and remembers it, so that a fault can hold the last safe
// command. Allocation-free after Init().
class TorqueOutput {
 public:
  void Init(Eigen::Index n) { prev_.setZero(n); }
  void Commit(double t, const Eigen::VectorXd& limit, double rate, Eigen::VectorXd* tau,
              hal::ArmCommand* command);
  void Hold(hal::ArmCommand* command) const { command->tau = prev_; }
  // Seconds since the last Commit (0 before the first).
  [[nodiscard]] double Elapsed(double t) const {
    return has_prev_ ? std::max(t - t_prev_, 0.0) : 0.0;
  }

 private:
  Eigen::VectorXd prev_;
  double t_prev_ = 0.0;
  bool has_prev_ = false;
};

}  // namespace omniumi::control
