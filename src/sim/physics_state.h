#pragma once
// The state mj_step advances from, and the inputs it reads, copied out of mjData (MuJoCo 2.2.2
// has no mj_getState): positions, velocities, activations, controls, the solver's warm start,
// mocap poses and the equality constraints switched on. Restoring one and calling mj_step
// steps the bare physics from that moment, e.g. to time an episode's physics without the twin.

#include <vector>

#include <mujoco/mujoco.h>

namespace omniumi::sim {

struct PhysicsState {
  std::vector<mjtNum> qpos, qvel, act, ctrl, warmstart, mocap_pos, mocap_quat;
  std::vector<mjtByte> eq_active;  // mjModel's in MuJoCo 2.2.2
  mjtNum time = 0.0;

  static PhysicsState Take(const mjModel* m, const mjData* d);
  // Into d and m's eq_active (same model sizes).
  void Restore(mjModel* m, mjData* d) const;
};

}  // namespace omniumi::sim
