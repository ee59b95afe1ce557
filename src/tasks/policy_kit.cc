#include "tasks/policy_kit.h"

namespace omniumi::tasks::kit {

bool WaypointFollower::Toward(const Eigen::Vector3d& goal, double scale) {
  const Eigen::Vector3d e = goal - cmd_;
  const double step = step_ * scale;
  if (e.norm() <= step) {
    cmd_ = goal;
    return true;
  }
  cmd_ += step * e.normalized();
  return false;
}

Action ActionAt(const TaskObservation& obs, const Eigen::Vector3d& p_base_tcp, double width,
                const Eigen::Vector3d& f_start) {
  Action a;
  a.d = obs.T_base_start.inverse() * p_base_tcp;
  a.w_g = width;
  a.f = f_start;
  return a;
}

}  // namespace omniumi::tasks::kit
