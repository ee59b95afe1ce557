#include "runtime/executor.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "runtime/control_log.h"

namespace omniumi::runtime {

Eigen::Isometry3d InterpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                  double s) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = a.translation() + s * (b.translation() - a.translation());
  out.linear() = Eigen::Quaterniond(a.linear())
                     .slerp(s, Eigen::Quaterniond(b.linear()))
                     .normalized()
                     .toRotationMatrix();
  return out;
}

TargetExecutor::TargetExecutor(const control::StiffnessSchedule::Spec& schedule, double period_s)
    : schedule_(schedule), period_(period_s) {
  if (!(period_s > 0.0) || !std::isfinite(period_s))
    throw core::UserError("control period " + std::to_string(period_s) + " s must be positive");
  k_from_ = k_to_ = Eigen::Vector3d::Constant(schedule.k_max);
}

void TargetExecutor::Start(const Eigen::Isometry3d& T_base_start) {
  T_base_start_ = T_base_start;
  from_ = to_ = T_base_start;
  active_ = true;
  if (log_ != nullptr) {
    log_->started = true;
    log_->start_tick = scheduler_ ? scheduler_->ticks() : 0;
    log_->T_base_start = T_base_start;
  }
}

void TargetExecutor::Register(Scheduler* s, ArmStack* arm, double rate_hz) {
  scheduler_ = s;
  s->Add("task.target", Stage::kRead, rate_hz, [this, arm](double t, double) {
    Eigen::Isometry3d T;
    Eigen::Vector3d k;
    if (!Target(t, &T, &k)) return core::Status::Ok();
    return arm->SetTarget(T, k);
  });
}

void TargetExecutor::Command(double t, const Eigen::Isometry3d& T_start_goal,
                             const Eigen::Vector3d& f_start) {
  if (log_ != nullptr)
    log_->commands.push_back({scheduler_ ? scheduler_->ticks() : 0, t, T_start_goal, f_start});
  const control::VirtualTarget vt = control::ComputeVirtualTarget(
      schedule_, T_base_start_ * T_start_goal, T_base_start_.linear() * f_start);
  from_ = InterpolatePose(from_, to_, std::clamp((t - seg_t0_) / period_, 0.0, 1.0));
  k_from_ = k_to_;
  to_ = vt.pose;
  k_to_ = vt.stiffness;
  seg_t0_ = t;
}

bool TargetExecutor::Target(double t, Eigen::Isometry3d* T_base_target,
                            Eigen::Vector3d* stiffness) const {
  if (!active_) return false;
  const double s = std::clamp((t - seg_t0_) / period_, 0.0, 1.0);
  *T_base_target = InterpolatePose(from_, to_, s);
  *stiffness = k_from_ + s * (k_to_ - k_from_);
  return true;
}

}  // namespace omniumi::runtime
