#include "control/execution.h"

namespace omniumi::control {
namespace {

// One adapter for the three controllers; only the admittance path consumes the measured force.
template <class Controller, bool kUsesForce>
class Adapter final : public CartesianExecution {
 public:
  Adapter(const RobotModel& m, const typename Controller::Spec& s) : c_(m, s) {}
  core::Status SetTarget(const Eigen::Isometry3d& p, const Eigen::Vector3d& k) override {
    return c_.SetTarget(p, k);
  }
  core::Status Update(double t, const hal::ArmState& s, const Eigen::Vector3d& f,
                      hal::ArmCommand* cmd) override {
    if constexpr (kUsesForce) {
      return c_.Update(t, s, f, cmd);
    } else {
      (void)f;
      return c_.Update(t, s, cmd);
    }
  }
  [[nodiscard]] bool faulted() const override { return c_.faulted(); }

 private:
  Controller c_;
};

}  // namespace

ExecutionPath ParseExecutionPath(const std::string& name) {
  if (name == "hybrid") return ExecutionPath::kHybrid;
  if (name == "cartesian") return ExecutionPath::kCartesian;
  if (name == "admittance") return ExecutionPath::kAdmittance;
  throw core::UserError("unknown controller '" + name +
                        "' (expected: hybrid, cartesian, admittance)");
}

const char* ExecutionPathName(ExecutionPath path) {
  switch (path) {
    case ExecutionPath::kHybrid:
      return "hybrid";
    case ExecutionPath::kCartesian:
      return "cartesian";
    case ExecutionPath::kAdmittance:
      return "admittance";
  }
  return "?";
}

std::unique_ptr<CartesianExecution> MakeExecution(ExecutionPath path, const RobotModel& model,
                                                  const ExecutionSpecs& specs) {
  switch (path) {
    case ExecutionPath::kHybrid:
      return std::make_unique<Adapter<HybridImpedanceController, false>>(model, specs.hybrid);
    case ExecutionPath::kCartesian:
      return std::make_unique<Adapter<CartesianImpedanceController, false>>(model, specs.cartesian);
    case ExecutionPath::kAdmittance:
      return std::make_unique<Adapter<AdmittanceController, true>>(model, specs.admittance);
  }
  throw core::UserError("unknown execution path");
}

}  // namespace omniumi::control
