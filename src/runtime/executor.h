#pragma once
// The policy executor: turns each action of a chunk (the TCP pose in the start frame and the
// predicted contact force, for the end of one control period) into the arm's virtual target
// (control::ComputeVirtualTarget with the force-scheduled stiffness), and moves the target
// there linearly over the period (translation linear, rotation by slerp, stiffness linear), at
// the arm's rate. A robot program and the twin run this same code between policy and arm.

#include <Eigen/Geometry>

#include "control/virtual_target.h"
#include "core/status.h"
#include "runtime/arm_stack.h"
#include "runtime/scheduler.h"

namespace omniumi::runtime {
struct ControlLog;
}  // namespace omniumi::runtime

namespace omniumi::runtime {

// a + s (b - a) for the translation, slerp for the rotation; s in [0, 1].
Eigen::Isometry3d InterpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s);

class TargetExecutor {
 public:
  // period_s: the control period each action spans (> 0). Throws core::UserError for a bad
  // schedule (control::StiffnessSchedule) or period.
  TargetExecutor(const control::StiffnessSchedule::Spec& schedule, double period_s);

  // From now on the target holds T_base_start (the TCP where the episode starts) at the
  // schedule's k_max until the first action.
  void Start(const Eigen::Isometry3d& T_base_start);
  // One action at time t: the pose it ends the period at (start frame) and the predicted force
  // (start frame). The target moves there from wherever it is at t.
  void Command(double t, const Eigen::Isometry3d& T_start_goal, const Eigen::Vector3d& f_start);
  // "task.target" (read stage, after the arm's read) at rate_hz: sets the arm's target from
  // Target(t) once started.
  void Register(Scheduler* scheduler, ArmStack* arm, double rate_hz);
  // When set, Start and every Command are appended (recording).
  void SetLog(ControlLog* log) { log_ = log; }
  // The target at t (false before Start).
  bool Target(double t, Eigen::Isometry3d* T_base_target, Eigen::Vector3d* stiffness) const;

  [[nodiscard]] bool active() const { return active_; }
  [[nodiscard]] double period() const { return period_; }
  [[nodiscard]] const Eigen::Isometry3d& T_base_start() const { return T_base_start_; }
  [[nodiscard]] const control::StiffnessSchedule& schedule() const { return schedule_; }

 private:
  control::StiffnessSchedule schedule_;
  double period_;
  bool active_ = false;
  Eigen::Isometry3d T_base_start_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d from_ = Eigen::Isometry3d::Identity(), to_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d k_from_, k_to_;
  double seg_t0_ = 0.0;
  Scheduler* scheduler_ = nullptr;
  ControlLog* log_ = nullptr;
};

}  // namespace omniumi::runtime
