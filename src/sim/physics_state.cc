#include "sim/physics_state.h"

#include <algorithm>

namespace omniumi::sim {

PhysicsState PhysicsState::Take(const mjModel* m, const mjData* d) {
  const auto v = [](const mjtNum* p, int n) { return std::vector<mjtNum>(p, p + n); };
  PhysicsState s;
  s.qpos = v(d->qpos, m->nq);
  s.qvel = v(d->qvel, m->nv);
  s.act = v(d->act, m->na);
  s.ctrl = v(d->ctrl, m->nu);
  s.warmstart = v(d->qacc_warmstart, m->nv);
  s.mocap_pos = v(d->mocap_pos, 3 * m->nmocap);
  s.mocap_quat = v(d->mocap_quat, 4 * m->nmocap);
  s.eq_active.assign(m->eq_active, m->eq_active + m->neq);
  s.time = d->time;
  return s;
}

void PhysicsState::Restore(mjModel* m, mjData* d) const {
  std::copy(qpos.begin(), qpos.end(), d->qpos);
  std::copy(qvel.begin(), qvel.end(), d->qvel);
  std::copy(act.begin(), act.end(), d->act);
  std::copy(ctrl.begin(), ctrl.end(), d->ctrl);
  std::copy(warmstart.begin(), warmstart.end(), d->qacc_warmstart);
  std::copy(mocap_pos.begin(), mocap_pos.end(), d->mocap_pos);
  std::copy(mocap_quat.begin(), mocap_quat.end(), d->mocap_quat);
  std::copy(eq_active.begin(), eq_active.end(), m->eq_active);
  d->time = time;
}

}  // namespace omniumi::sim
