#include "runtime/observer.h"

#include <stdexcept>

namespace omniumi::runtime {

namespace {

Eigen::Isometry3d TcpOf(ArmStack* arm) {
  const std::optional<Eigen::Isometry3d> T = arm->TcpPose();
  if (!T) throw std::logic_error("runtime::Observer: the arm has no Cartesian path");
  return *T;
}

}  // namespace

const Eigen::Isometry3d& Observer::Start() {
  T_base_start_ = TcpOf(arm_);
  return T_base_start_;
}

void Observer::Observe(double t, double t_episode, double gripper_command, Observation* obs) {
  obs->t = t_episode;
  sensing_->Assemble(t, &obs->frame);
  for (std::size_t k = 0; k < stale_.size(); ++k)
    if (obs->frame.status[k].faults & sensors::kFaultStale) ++stale_[k];
  obs->T_start_tcp = T_base_start_.inverse() * *arm_->TcpPose();
  obs->T_base_start = T_base_start_;
  obs->gripper_width = gripper_->state().width;
  obs->gripper_command = gripper_command;
}

}  // namespace omniumi::runtime
