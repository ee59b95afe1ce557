#pragma once
// Damped least-squares inverse kinematics (paper eq. ik_main):
//   dq = J^T (J J^T + lambda^2 I)^-1 xi(T_target, T(q)),  q_d = q + dq
// with xi = [p_target - p; Log(R_target R^T)] in the base frame (core::PoseError), the step
// limited in task space and the result clamped to the joint limits. One Step() is what the
// hybrid impedance controller runs every tick; Solve() iterates it for a full IK solution.
// Allocation-free after construction.

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/kinematics.h"
#include "control/robot_model.h"
#include "core/rng.h"
#include "core/rotation.h"

namespace omniumi::control {

class DlsIk {
 public:
  struct Spec {
    double damping = 0.02;       // lambda (m-equivalent); larger = smoother near singularities
    double max_step_pos = 0.05;  // m, task-space step limit per iteration
    double max_step_rot = 0.2;   // rad
    int max_iterations = 200;    // Solve()
    double tol_pos = 1e-5;       // m
    double tol_rot = 1e-4;       // rad
    double limit_margin = 1e-3;  // rad or m kept inside the joint limits
    int restarts = 20;           // Solve(): restarts from random configurations if stuck
    std::uint64_t seed = 1;      // of the restart configurations (deterministic)
  };
  // Throws core::UserError for non-positive damping, steps, tolerances or iterations.
  DlsIk(const RobotModel& model, const Spec& spec);

  // One DLS step from q towards target: writes q_d (dim nq), returns the pose error before the
  // step. Non-finite inputs leave q_d = q and return a non-finite error.
  const core::Vector6d& Step(const Eigen::VectorXd& q, const Eigen::Isometry3d& target,
                             Eigen::VectorXd* q_d);
  // Iterates Step from q0; if that does not converge (local minimum, joint limits), restarts from
  // up to spec.restarts random configurations within the limits. True when within tolerance;
  // q (dim nq) holds the best iterate. Not a real-time call.
  bool Solve(const Eigen::VectorXd& q0, const Eigen::Isometry3d& target, Eigen::VectorXd* q);
  // Restarts used by the last Solve().
  [[nodiscard]] int restarts_used() const { return restarts_used_; }

  [[nodiscard]] const Spec& spec() const { return spec_; }
  [[nodiscard]] int iterations() const { return iterations_; }
  // Kinematics of the last Step's q (pose and Jacobian), reusable by callers.
  [[nodiscard]] const KinematicsData& kinematics() const { return data_; }

 private:
  const RobotModel& model_;
  Spec spec_;
  KinematicsData data_;
  core::Vector6d xi_, step_;
  Eigen::VectorXd dq_, q_iter_;
  int iterations_ = 0;
  int restarts_used_ = 0;
  core::Rng rng_;

  bool Descend(const Eigen::Isometry3d& target, Eigen::VectorXd* q, double* cost);
};

}  // namespace omniumi::control
