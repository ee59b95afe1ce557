#pragma once
// Shared validation and limiting for the joint-torque controllers.

#include <Eigen/Core>

#include "control/robot_model.h"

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

}  // namespace omniumi::control
