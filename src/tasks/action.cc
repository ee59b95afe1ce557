#include "tasks/action.h"

#include <cmath>

namespace omniumi::tasks {

std::array<double, kActionDim> Action::ToArray() const {
  return {d.x(),  d.y(),  d.z(), r6d[0], r6d[1], r6d[2], r6d[3],
          r6d[4], r6d[5], f.x(), f.y(),  f.z(),  w_g};
}

Action Action::FromArray(const double* a) {
  Action x;
  x.d = Eigen::Vector3d(a[0], a[1], a[2]);
  for (int i = 0; i < 6; ++i) x.r6d[i] = a[3 + i];
  x.f = Eigen::Vector3d(a[9], a[10], a[11]);
  x.w_g = a[12];
  return x;
}

std::string CheckAction(const Action& a) {
  const auto v = a.ToArray();
  for (int i = 0; i < kActionDim; ++i)
    if (!std::isfinite(v[static_cast<size_t>(i)]))
      return "action component " + std::to_string(i) + " is not finite";
  if (a.d.norm() > 1.5) return "position offset beyond 1.5 m";
  const Eigen::Vector3d c0 = a.r6d.head<3>(), c1 = a.r6d.tail<3>();
  if (c0.norm() < 1e-6 || c1.norm() < 1e-6 || c0.cross(c1).norm() < 1e-6 * c0.norm() * c1.norm())
    return "degenerate 6-D rotation";
  if (a.f.norm() > 100.0) return "predicted force beyond 100 N";
  if (a.w_g < 0.0 || a.w_g > 0.1) return "gripper width outside [0, 0.1] m";
  return "";
}

}  // namespace omniumi::tasks
