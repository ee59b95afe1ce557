#pragma once
// Contact forces from MuJoCo's solution, summed the way the load cells and metrics read them.

#include <mujoco/mujoco.h>
#include <Eigen/Core>

namespace omniumi::sim {

// Total force (world frame, N) that every contact applies to the geoms of `body`.
Eigen::Vector3d ContactForceOnBody(const mjModel* m, const mjData* d, int body);

// Sum of the normal forces (N, mj_contactForce's first component) of the contacts that touch
// geom a or geom b (b = -1: only a), in contact order.
double NormalForceOnGeoms(const mjModel* m, const mjData* d, int a, int b = -1);

// The contacts between geoms a and b: their total normal force (N) and its centre of pressure
// (world frame; the origin when there is no force). pressing_only: count only contacts that
// push (normal force > 0).
struct PairContact {
  double force = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // sum of force * position
  [[nodiscard]] Eigen::Vector3d centre() const {
    return force > 0.0 ? Eigen::Vector3d(moment / force) : Eigen::Vector3d::Zero();
  }
};
PairContact ContactBetween(const mjModel* m, const mjData* d, int a, int b, bool pressing_only);

}  // namespace omniumi::sim
