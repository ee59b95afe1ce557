#include "tasks/cup_task.h"

#include <cmath>

#include "sim/contacts.h"
#include "sim/model.h"
#include "tasks/metrics.h"

namespace omniumi::tasks {

CupTask::CupTask()
    : Task({
          {"wall_stiffness_min", 300.0, 10.0, 5000.0,
           "N/m; each cup's compliant wall patches draw their spring in [min, max]"},
          {"wall_stiffness_max", 1000.0, 10.0, 5000.0, "(thin PET wall bending stiffness)"},
          {"cup_mass_spread", 0.2, 0.0, 0.5, "cup masses within +-spread x 5 g"},
          {"friction_min", 0.3, 0.05, 1.0, "PET-on-PET friction drawn in [min, max]"},
          {"friction_max", 0.45, 0.05, 1.0, ""},
          {"light_spread", 0.2, 0.0, 0.9, "light intensities scaled within +-spread"},
          {"drop_distance_m", 0.05, 0.01, 0.3, "a cup this far below its held place has dropped"},
      }) {}

void CupTask::Randomize(core::Rng& rng, mjModel* m, mjData*) {
  const Params& p = params_;
  const double lo = p.Get("wall_stiffness_min"), hi = std::max(lo, p.Get("wall_stiffness_max"));
  k_outer_ = rng.Uniform(lo, hi);
  k_inner_ = rng.Uniform(lo, hi);
  for (const char* j : {"outer_patch1", "outer_patch4"})
    m->jnt_stiffness[sim::RequireId(m, mjOBJ_JOINT, j, scene())] = k_outer_;
  for (const char* j : {"inner_patch1", "inner_patch4"})
    m->jnt_stiffness[sim::RequireId(m, mjOBJ_JOINT, j, scene())] = k_inner_;
  outer_ = sim::RequireId(m, mjOBJ_BODY, "cup_outer", scene());
  inner_ = sim::RequireId(m, mjOBJ_BODY, "cup_inner", scene());
  const double spread = p.Get("cup_mass_spread");
  const double so = rng.Uniform(1.0 - spread, 1.0 + spread),
               si = rng.Uniform(1.0 - spread, 1.0 + spread);
  mass_outer_ = mass_inner_ = 0.0;
  for (int b = 0; b < m->nbody; ++b) {
    int root = b;
    while (root != 0 && root != outer_ && root != inner_) root = m->body_parentid[root];
    if (root == outer_) ScaleBodyMass(m, b, so), mass_outer_ += m->body_mass[b];
    if (root == inner_) ScaleBodyMass(m, b, si), mass_inner_ += m->body_mass[b];
  }
  const double flo = p.Get("friction_min"), fhi = std::max(flo, p.Get("friction_max"));
  friction_ = rng.Uniform(flo, fhi);
  for (int g = 0; g < m->ngeom; ++g) {
    int root = m->geom_bodyid[g];
    while (root != 0 && root != outer_ && root != inner_) root = m->body_parentid[root];
    if (root == outer_ || root == inner_) m->geom_friction[3 * g] = friction_;
  }
  ScaleLights(rng, m, p.Get("light_spread"));
}

void CupTask::Begin(const mjModel* m, mjData*) {
  finger_l_ = sim::RequireId(m, mjOBJ_JOINT, "finger_left", scene());
  finger_r_ = sim::RequireId(m, mjOBJ_JOINT, "finger_right", scene());
  width0_ = inner_drop_opening_ = outer_drop_opening_ = -1.0;
  inner_drop_t_ = outer_drop_t_ = inner_drop_force_ = -1.0;
  started_ = false;
}

void CupTask::Start(mjModel* m, mjData* d) {
  for (const char* w : {"hold_outer", "hold_inner"})
    m->eq_active[sim::RequireId(m, mjOBJ_EQUALITY, w, scene())] = 0;
  const Eigen::Vector3d p_world_tcp =
      Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * tcp_site_);
  outer_rel0_ = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * outer_) - p_world_tcp;
  inner_rel0_ = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * inner_) - p_world_tcp;
  started_ = true;
}

std::pair<double, double> CupTask::Drops(const mjData* d) const {
  const Eigen::Vector3d p_world_tcp =
      Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * tcp_site_);
  const auto below = [&](int body, const Eigen::Vector3d& rel0) {
    return (Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body) - p_world_tcp).z() - rel0.z();
  };
  return {below(inner_, inner_rel0_), below(outer_, outer_rel0_)};
}

void CupTask::Monitor(double t, const mjModel* m, const mjData* d) {
  if (!started_) return;
  pad_force_ = sim::NormalForceOnGeoms(m, d, pad_left_);
  const double drop = params_.Get("drop_distance_m");
  const auto [dz_in, dz_out] = Drops(d);
  const double width =
      0.076 - d->qpos[m->jnt_qposadr[finger_l_]] - d->qpos[m->jnt_qposadr[finger_r_]];
  if (width0_ < 0) width0_ = width;
  if (inner_drop_t_ < 0 && dz_in < -0.005) {
    inner_drop_t_ = t;  // the moment it starts to leave
    inner_drop_force_ = pad_force_;
    inner_drop_opening_ = width - width0_;
  }
  if (outer_drop_t_ < 0 && dz_out < -0.005) outer_drop_opening_ = width - width0_;
  if (inner_drop_t_ >= 0 && dz_in > -0.005) inner_drop_t_ = -1.0;  // back: a wobble
  if (outer_drop_t_ < 0 && dz_out < -drop) outer_drop_t_ = t;
}

bool CupTask::Done(double t) const {
  if (outer_drop_t_ >= 0) return t - outer_drop_t_ > 0.5;
  return inner_drop_t_ >= 0 && t - inner_drop_t_ > 2.5;
}

void CupTask::Finish(const mjModel*, const mjData* d, EpisodeResult* r) {
  const double drop = params_.Get("drop_distance_m");
  const auto [dz_in, dz_out] = Drops(d);
  const CupOutcome c = ClassifyCupRelease(dz_in, dz_out, drop);
  const bool inner_dropped = dz_in < -drop, outer_dropped = dz_out < -drop;
  r->metrics["inner_dropped"] = inner_dropped ? 1.0 : 0.0;
  r->metrics["outer_dropped"] = outer_dropped ? 1.0 : 0.0;
  r->metrics["inner_drop_time_s"] = inner_drop_t_;
  r->metrics["outer_drop_time_s"] = outer_drop_t_;
  r->metrics["pad_force_at_inner_drop_N"] = inner_drop_force_;
  r->metrics["pad_force_end_N"] = pad_force_;
  r->metrics["opening_at_inner_drop_m"] = inner_drop_opening_;
  r->metrics["opening_at_outer_drop_m"] = outer_drop_opening_;
  r->metrics["wall_stiffness_outer_N_m"] = k_outer_;
  r->metrics["wall_stiffness_inner_N_m"] = k_inner_;
  r->metrics["friction"] = friction_;
  r->metrics["cup_mass_outer_kg"] = mass_outer_;
  r->metrics["cup_mass_inner_kg"] = mass_inner_;
  r->success = c.success;
  r->outcome = c.outcome;
  r->reason = r->outcome == "both_dropped" ? "the outer cup fell too"
              : r->outcome == "selective_release"
                  ? "the inner cup dropped, the outer one is still held"
                  : "the inner cup never dropped";
}

}  // namespace omniumi::tasks
