#include "tasks/bottle_task.h"

#include <cmath>

#include "sim/model.h"
#include "sim/pose.h"

namespace omniumi::tasks {

BottleTask::BottleTask()
    : Task({
          {"mass_kg", 0.57, 0.1, 2.0, "nominal bottle mass (550 mL water + 20 g PET and cap)"},
          {"mass_spread", 0.08, 0.0, 0.5, "mass drawn uniformly within +-spread x nominal"},
          {"radius_m", 0.0325, 0.02, 0.036, "nominal bottle radius (65 mm diameter)"},
          {"radius_spread_m", 0.001, 0.0, 0.005, "radius drawn within +-spread (production)"},
          {"friction_min", 0.6, 0.1, 2.0, "PET-on-gel friction drawn uniformly in [min, max]"},
          {"friction_max", 0.9, 0.1, 2.0, "(dry to slightly moist)"},
          {"position_spread_m", 0.03, 0.0, 0.06, "bottle x and y drawn within +-spread"},
          {"light_spread", 0.2, 0.0, 0.9, "light intensities scaled within +-spread"},
          {"slip_threshold_m", 0.01, 0.001, 0.1, "slip beyond this fails the episode"},
      }) {}

void BottleTask::Randomize(core::Rng& rng, mjModel* m, mjData* d) {
  bottle_ = sim::RequireId(m, mjOBJ_BODY, "bottle", scene());
  body_geom_ = sim::RequireId(m, mjOBJ_GEOM, "bottle_body", scene());
  cap_geom_ = sim::RequireId(m, mjOBJ_GEOM, "bottle_cap", scene());
  const Params& p = params_;
  const double mass_nominal = m->body_mass[bottle_];
  mass_ = p.Get("mass_kg") * rng.Uniform(1.0 - p.Get("mass_spread"), 1.0 + p.Get("mass_spread"));
  ScaleBodyMass(m, bottle_, mass_ / mass_nominal);
  radius_ = p.Get("radius_m") + rng.Uniform(-1.0, 1.0) * p.Get("radius_spread_m");
  half_height_ = m->geom_size[3 * body_geom_ + 1];
  m->geom_size[3 * body_geom_] = radius_;
  m->geom_rbound[body_geom_] = std::hypot(radius_, half_height_);
  const double lo = p.Get("friction_min"), hi = std::max(lo, p.Get("friction_max"));
  friction_ = rng.Uniform(lo, hi);
  for (int g : {body_geom_, cap_geom_}) m->geom_friction[3 * g] = friction_;
  const double spread = p.Get("position_spread_m");
  const int adr = m->jnt_qposadr[m->body_jntadr[bottle_]];
  d->qpos[adr + 0] = 0.5 + rng.Uniform(-spread, spread);
  d->qpos[adr + 1] = 0.0 + rng.Uniform(-spread, spread);
  d->qpos[adr + 2] = half_height_ + 0.002;  // on its feet (1 mm proud), dropped from 1 mm
  ScaleLights(rng, m, p.Get("light_spread"));
}

void BottleTask::Begin(const mjModel* m, mjData*) {
  tray_ = sim::RequireId(m, mjOBJ_BODY, "tray", scene());
  s_ = State{};
  grasp_ = GraspTracker();
}

void BottleTask::Monitor(double t, const mjModel* m, const mjData* d) {
  bool left = false, right = false, other_contact = false;
  double pad_force = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool b1 = m->geom_bodyid[c.geom1] == bottle_;
    const bool b2 = m->geom_bodyid[c.geom2] == bottle_;
    if (!b1 && !b2) continue;
    const int other = b1 ? c.geom2 : c.geom1;
    if (other == pad_left_ || other == pad_right_) {
      (other == pad_left_ ? left : right) = true;
      mjtNum f[6];
      mj_contactForce(m, d, i, f);
      pad_force += f[0];
    } else {
      other_contact = true;
    }
  }
  const bool pad_contact = left || right;
  const Eigen::Vector3d p_world_bottle = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * bottle_);
  const Eigen::Vector3d p_world_tcp =
      Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * tcp_site_);
  const Eigen::Matrix3d R_world_tcp = sim::SitePose(d, tcp_site_).linear();
  const Eigen::Vector3d p_tcp_bottle = R_world_tcp.transpose() * (p_world_bottle - p_world_tcp);
  const double lift = p_world_bottle.z() - half_height_ - 0.001;
  s_.max_lift = std::max(s_.max_lift, lift);
  // A set-down leaves the bottle in the tray, within 2 cm of its base.
  const Eigen::Vector3d p_tray_bottle =
      p_world_bottle - Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * tray_);
  const bool zone =
      std::abs(p_tray_bottle.x()) < 0.096 && std::abs(p_tray_bottle.y()) < 0.076 && lift < 0.028;
  grasp_.Update({t, left, right, p_tcp_bottle.z(), zone});
  if (grasp_.established() && !grasp_.ended() && left && right && lift > 0.005 && !other_contact) {
    s_.force_sum += 0.5 * pad_force;  // per pad
    ++s_.force_n;
  }
  const double speed =
      Eigen::Map<const Eigen::Vector3d>(d->qvel + m->jnt_dofadr[m->body_jntadr[bottle_]]).norm();
  s_.last_speed = speed;
  if (grasp_.ended() && !pad_contact && speed < 0.01) {
    if (s_.rest_since < 0) s_.rest_since = t;
  } else {
    s_.rest_since = -1.0;
  }
}

bool BottleTask::Done(double t) const { return s_.rest_since >= 0 && t - s_.rest_since > 1.0; }

void BottleTask::Finish(const mjModel* m, const mjData* d, EpisodeResult* r) {
  (void)m;
  const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * bottle_);
  const Eigen::Vector3d tray = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * tray_);
  const double tilt = std::acos(std::clamp(d->xmat[9 * bottle_ + 8], -1.0, 1.0));
  // Tray: inner footprint 0.192 x 0.152 m, base top 8 mm above the table.
  const Eigen::Vector3d q = p - tray;
  const double bottom = p.z() - half_height_ * std::cos(tilt);
  const bool in_tray =
      std::abs(q.x()) < 0.096 && std::abs(q.y()) < 0.076 && bottom < 0.03 && bottom > 0.0;
  const bool upright = tilt < 15.0 * 3.14159265358979 / 180.0;
  const double threshold = params_.Get("slip_threshold_m");
  const bool slipped = grasp_.slip() > threshold || grasp_.lost();
  r->metrics["slip_m"] = grasp_.slip();
  r->metrics["slip_threshold_m"] = threshold;
  r->metrics["max_lift_m"] = s_.max_lift;
  r->metrics["in_tray"] = in_tray ? 1.0 : 0.0;
  r->metrics["upright"] = upright ? 1.0 : 0.0;
  r->metrics["tilt_deg"] = tilt * 180.0 / 3.14159265358979;
  r->metrics["mean_pad_force_N"] =
      s_.force_n > 0 ? s_.force_sum / static_cast<double>(s_.force_n) : 0.0;
  r->metrics["release_time_s"] = grasp_.ended_at();
  r->metrics["bottle_speed_end_m_s"] = s_.last_speed;
  r->metrics["bottle_mass_kg"] = mass_;
  r->metrics["bottle_radius_m"] = radius_;
  r->metrics["friction"] = friction_;
  r->metrics["lost_grasp"] = grasp_.lost() ? 1.0 : 0.0;
  const bool held = grasp_.touching();
  r->success = in_tray && upright && !slipped && !held;
  if (!grasp_.established()) {
    r->outcome = "missed";
    r->reason = "the pads never closed on the bottle";
  } else if (slipped) {
    r->outcome = "slipped";
    r->reason = grasp_.lost() ? "the grasp lost the bottle before the tray"
                              : "the bottle slipped " + std::to_string(1e3 * grasp_.slip()) +
                                    " mm in the grasp";
  } else if (held) {
    r->outcome = "not_released";
    r->reason = "the episode ended with the bottle still in the gripper";
  } else if (!in_tray || !upright) {
    r->outcome = "misplaced";
    r->reason = in_tray ? "the bottle fell over in the tray" : "the bottle is not in the tray";
  } else {
    r->outcome = "placed";
    r->reason = "placed upright in the tray without slipping";
  }
}

}  // namespace omniumi::tasks
