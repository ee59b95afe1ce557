#include "control/execution.h"

namespace omniumi::control {
namespace {

class Hybrid final : public CartesianExecution {
 public:
  Hybrid(const RobotModel& m, const HybridImpedanceController::Spec& s) : c_(m, s) {}
  core::Status SetTarget(const Eigen::Isometry3d& p, const Eigen::Vector3d& k) override {
    return c_.SetTarget(p, k);
  }
  core::Status Update(double t, const hal::ArmState& s, const Eigen::Vector3d&,
                      hal::ArmCommand* cmd) override {
    return c_.Update(t, s, cmd);
  }
  [[nodiscard]] bool faulted() const override { return c_.faulted(); }

 private:
  HybridImpedanceController c_;
};

class Cartesian final : public CartesianExecution {
 public:
  Cartesian(const RobotModel& m, const CartesianImpedanceController::Spec& s) : c_(m, s) {}
  core::Status SetTarget(const Eigen::Isometry3d& p, const Eigen::Vector3d& k) override {
    return c_.SetTarget(p, k);
  }
  core::Status Update(double t, const hal::ArmState& s, const Eigen::Vector3d&,
                      hal::ArmCommand* cmd) override {
    return c_.Update(t, s, cmd);
  }
  [[nodiscard]] bool faulted() const override { return c_.faulted(); }

 private:
  CartesianImpedanceController c_;
};

class Admittance final : public CartesianExecution {
 public:
  Admittance(const RobotModel& m, const AdmittanceController::Spec& s) : c_(m, s) {}
  core::Status SetTarget(const Eigen::Isometry3d& p, const Eigen::Vector3d& k) override {
    return c_.SetTarget(p, k);
  }
  core::Status Update(double t, const hal::ArmState& s, const Eigen::Vector3d& f,
                      hal::ArmCommand* cmd) override {
    return c_.Update(t, s, f, cmd);
  }
  [[nodiscard]] bool faulted() const override { return c_.faulted(); }

 private:
  AdmittanceController c_;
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
      return std::make_unique<Hybrid>(model, specs.hybrid);
    case ExecutionPath::kCartesian:
      return std::make_unique<Cartesian>(model, specs.cartesian);
    case ExecutionPath::kAdmittance:
      return std::make_unique<Admittance>(model, specs.admittance);
  }
  throw core::UserError("unknown execution path");
}

}  // namespace omniumi::control
