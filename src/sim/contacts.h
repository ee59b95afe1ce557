#pragma once
// Contact forces from MuJoCo's solution, summed the way the load cells and metrics read them.

#include <mujoco/mujoco.h>
#include <Eigen/Core>

namespace omniumi::sim {

// Total force (world frame, N) that every contact applies to the geoms of `body`.
Eigen::Vector3d ContactForceOnBody(const mjModel* m, const mjData* d, int body);

}  // namespace omniumi::sim
