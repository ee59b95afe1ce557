#include "sim/contacts.h"

namespace omniumi::sim {

Eigen::Vector3d ContactForceOnBody(const mjModel* m, const mjData* d, int body) {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool on1 = m->geom_bodyid[c.geom1] == body, on2 = m->geom_bodyid[c.geom2] == body;
    if (on1 == on2) continue;  // not this body's, or between two of its own geoms
    mjtNum local[6];
    mj_contactForce(m, d, i, local);
    // The contact frame's rows are its axes in the world (the first: the normal, from geom1 to
    // geom2); the force acts on geom2, and its opposite on geom1.
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) f[k] += c.frame[3 * r + k] * local[r];
    total += on2 ? f : Eigen::Vector3d(-f);
  }
  return total;
}

double NormalForceOnGeoms(const mjModel* m, const mjData* d, int a, int b) {
  double f = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool on_a = c.geom1 == a || c.geom2 == a;
    const bool on_b = b >= 0 && (c.geom1 == b || c.geom2 == b);
    if (!on_a && !on_b) continue;
    mjtNum w[6];
    mj_contactForce(m, d, i, w);
    f += w[0];
  }
  return f;
}

PairContact ContactBetween(const mjModel* m, const mjData* d, int a, int b, bool pressing_only) {
  PairContact p;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (!((c.geom1 == a && c.geom2 == b) || (c.geom2 == a && c.geom1 == b))) continue;
    mjtNum w[6];
    mj_contactForce(m, d, i, w);
    if (pressing_only && w[0] <= 0.0) continue;
    p.force += w[0];
    p.moment += w[0] * Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]);
  }
  return p;
}

}  // namespace omniumi::sim
