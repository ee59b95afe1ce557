#include "sim/render_state.h"

#include <algorithm>
#include <cstddef>

namespace omniumi::sim {

namespace {

// The mjData arrays mjv_updateScene reads to place what it draws, with their lengths: bodies
// (frames, inertia boxes, tracking cameras, skins), geoms, sites, cameras, lights, joints
// and tendon paths.
template <typename F>
void ForEachArray(const mjModel* m, const mjData* d, F&& f) {
  const int nb = m->nbody, ng = m->ngeom, ns = m->nsite, nc = m->ncam, nl = m->nlight, nj = m->njnt;
  f(d->xpos, 3 * nb);
  f(d->xquat, 4 * nb);
  f(d->xmat, 9 * nb);
  f(d->xipos, 3 * nb);
  f(d->ximat, 9 * nb);
  f(d->subtree_com, 3 * nb);
  f(d->geom_xpos, 3 * ng);
  f(d->geom_xmat, 9 * ng);
  f(d->site_xpos, 3 * ns);
  f(d->site_xmat, 9 * ns);
  f(d->cam_xpos, 3 * nc);
  f(d->cam_xmat, 9 * nc);
  f(d->light_xpos, 3 * nl);
  f(d->light_xdir, 3 * nl);
  f(d->xanchor, 3 * nj);
  f(d->xaxis, 3 * nj);
  f(d->ten_length, m->ntendon);
  f(d->wrap_xpos, 6 * m->nwrap);
}

}  // namespace

void RenderState::Capture(const mjModel* m, const mjData* d) {
  state_.clear();
  ForEachArray(m, d, [&](const mjtNum* p, int len) { state_.insert(state_.end(), p, p + len); });
  wraps_.clear();
  wraps_.insert(wraps_.end(), d->ten_wrapadr, d->ten_wrapadr + m->ntendon);
  wraps_.insert(wraps_.end(), d->ten_wrapnum, d->ten_wrapnum + m->ntendon);
  wraps_.insert(wraps_.end(), d->wrap_obj, d->wrap_obj + 2 * m->nwrap);
}

void RenderState::Apply(const mjModel* m, mjData* d) const {
  std::size_t at = 0;
  ForEachArray(m, d, [&](const mjtNum* p, int len) {
    std::copy(state_.begin() + static_cast<std::ptrdiff_t>(at),
              state_.begin() + static_cast<std::ptrdiff_t>(at) + len, const_cast<mjtNum*>(p));
    at += static_cast<std::size_t>(len);
  });
  const int nt = m->ntendon, nw = m->nwrap;
  std::copy(wraps_.begin(), wraps_.begin() + nt, d->ten_wrapadr);
  std::copy(wraps_.begin() + nt, wraps_.begin() + 2 * nt, d->ten_wrapnum);
  std::copy(wraps_.begin() + 2 * nt, wraps_.begin() + 2 * nt + 2 * nw, d->wrap_obj);
}

}  // namespace omniumi::sim
