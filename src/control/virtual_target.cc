#include "control/virtual_target.h"

#include <algorithm>
#include <cmath>

#include "core/status.h"

namespace omniumi::control {

StiffnessSchedule::StiffnessSchedule(const Spec& spec) : spec_(spec) {
  if (!std::isfinite(spec.k_max + spec.k_min + spec.f_scale) || !(spec.k_min > 0.0) ||
      !(spec.k_max >= spec.k_min) || !(spec.f_scale > 0.0)) {
    throw core::UserError(
        "stiffness schedule: need 0 < k_min <= k_max and f_scale > 0 (got k_min " +
        std::to_string(spec.k_min) + ", k_max " + std::to_string(spec.k_max) + ", f_scale " +
        std::to_string(spec.f_scale) + ")");
  }
}

double StiffnessSchedule::Stiffness(double force_magnitude) const {
  const double f = std::abs(force_magnitude);
  if (!std::isfinite(f)) return spec_.k_min;
  const double span = spec_.k_max - spec_.k_min;
  if (spec_.shape == Shape::kLinear)
    return std::max(spec_.k_min, spec_.k_max - span * f / spec_.f_scale);
  return spec_.k_min + span * std::exp(-f / spec_.f_scale);
}

Eigen::Vector3d StiffnessSchedule::Diagonal(const Eigen::Vector3d& f) const {
  return {Stiffness(f.x()), Stiffness(f.y()), Stiffness(f.z())};
}

VirtualTarget ComputeVirtualTarget(const StiffnessSchedule& schedule,
                                   const Eigen::Isometry3d& reference, const Eigen::Vector3d& f) {
  VirtualTarget vt;
  vt.stiffness = schedule.Diagonal(f);
  vt.displacement = f.cwiseQuotient(vt.stiffness);
  vt.pose = reference;
  vt.pose.translation() = reference.translation() - vt.displacement;
  return vt;
}

}  // namespace omniumi::control
