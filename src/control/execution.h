#pragma once
// The three ways a Cartesian (virtual-target) command can be executed on the arm, behind one
// interface so that a run can select one (--controller hybrid|cartesian|admittance) and the
// paper's "admittance vs impedance" gap and gain tuning are measured on the same task:
//   kHybrid     virtual target -> DLS IK -> joint impedance with J^T K_x J gains (the paper's law)
//   kCartesian  franka_ros-style Cartesian impedance
//   kAdmittance admittance filter on the measured wrench driving a stiff position loop

#include <memory>
#include <string>

#include "control/admittance.h"
#include "control/cartesian_impedance.h"
#include "control/hybrid_impedance.h"

namespace omniumi::control {

enum class ExecutionPath { kHybrid, kCartesian, kAdmittance };

// "hybrid" | "cartesian" | "admittance"; anything else is a core::UserError listing the choices.
ExecutionPath ParseExecutionPath(const std::string& name);
const char* ExecutionPathName(ExecutionPath path);

class CartesianExecution {
 public:
  virtual ~CartesianExecution() = default;
  // Target pose and translational stiffness (e.g. from ComputeVirtualTarget), base frame.
  virtual core::Status SetTarget(const Eigen::Isometry3d& pose,
                                 const Eigen::Vector3d& stiffness) = 0;
  // f_ext: compensated external force on the tool, base frame (used by the admittance path).
  virtual core::Status Update(double t, const hal::ArmState& state, const Eigen::Vector3d& f_ext,
                              hal::ArmCommand* command) = 0;
  [[nodiscard]] virtual bool faulted() const = 0;
};

struct ExecutionSpecs {
  HybridImpedanceController::Spec hybrid;
  CartesianImpedanceController::Spec cartesian;
  AdmittanceController::Spec admittance;
};

std::unique_ptr<CartesianExecution> MakeExecution(ExecutionPath path, const RobotModel& model,
                                                  const ExecutionSpecs& specs);

}  // namespace omniumi::control
