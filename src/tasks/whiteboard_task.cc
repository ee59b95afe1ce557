#include "tasks/whiteboard_task.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/contacts.h"
#include "sim/model.h"
#include "sim/pose.h"
#include "sim/renderer.h"

namespace omniumi::tasks {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// Drawing area in board coordinates (origin at the surface's corner, m): 0.24 x 0.16 m.
constexpr double kDrawX0 = 0.08, kDrawX1 = 0.32, kDrawY0 = 0.07, kDrawY1 = 0.23;

}  // namespace

WhiteboardTask::WhiteboardTask()
    : Task({
          {"eraser_mass_kg", 0.15, 0.05, 1.0, "nominal eraser mass (ABS shell with a weight)"},
          {"mass_spread", 0.15, 0.0, 0.5, "mass drawn uniformly within +-spread x nominal"},
          {"felt_friction_min", 0.25, 0.05, 1.0, "felt-on-melamine friction drawn uniformly"},
          {"felt_friction_max", 0.35, 0.05, 1.0, "in [min, max] (kinetic, clean to dusty)"},
          {"board_height_spread_m", 0.005, 0.0, 0.02, "board surface height within +-spread"},
          {"board_tilt_deg", 2.0, 0.0, 5.0, "board tilt about x and y each within +-this"},
          {"position_spread_m", 0.02, 0.0, 0.04, "eraser x and y drawn within +-spread"},
          {"light_spread", 0.2, 0.0, 0.9, "light intensities scaled within +-spread"},
          {"strokes", 6, 1, 20, "random marker strokes drawn in the 0.24 x 0.16 m area"},
          {"p_min_Pa", 700, 0, 1e4, "ink wear: pressure below which the felt slides over ink"},
          {"wear_to_erase", 60, 1, 1e4, "ink wear (Pa m above p_min) that cleans a cell"},
      }) {}

void WhiteboardTask::Randomize(core::Rng& rng, mjModel* m, mjData* d) {
  board_ = sim::RequireId(m, mjOBJ_BODY, "board", scene());
  board_geom_ = sim::RequireId(m, mjOBJ_GEOM, "board", scene());
  eraser_ = sim::RequireId(m, mjOBJ_BODY, "eraser", scene());
  felt_ = sim::RequireId(m, mjOBJ_GEOM, "eraser_felt", scene());
  block_ = sim::RequireId(m, mjOBJ_GEOM, "eraser_block", scene());
  ink_tex_ = mj_name2id(m, mjOBJ_TEXTURE, "ink");
  hx_ = m->geom_size[3 * felt_];
  hy_ = m->geom_size[3 * felt_ + 1];
  const Params& p = params_;
  const double mass_nominal = m->body_mass[eraser_];
  mass_ =
      p.Get("eraser_mass_kg") * rng.Uniform(1.0 - p.Get("mass_spread"), 1.0 + p.Get("mass_spread"));
  ScaleBodyMass(m, eraser_, mass_ / mass_nominal);
  const double lo = p.Get("felt_friction_min"), hi = std::max(lo, p.Get("felt_friction_max"));
  felt_friction_ = rng.Uniform(lo, hi);
  m->geom_friction[3 * felt_] = felt_friction_;
  m->geom_friction[3 * board_geom_] = std::min(m->geom_friction[3 * board_geom_], felt_friction_);
  // Board: height and tilt (a static body: its pose is model data).
  const double hs = p.Get("board_height_spread_m"), tilt = p.Get("board_tilt_deg") * kDeg;
  height_offset_ = rng.Uniform(-hs, hs);
  tilt_x_ = rng.Uniform(-tilt, tilt);
  tilt_y_ = rng.Uniform(-tilt, tilt);
  m->body_pos[3 * board_ + 2] += height_offset_;
  const Eigen::Quaterniond q = Eigen::AngleAxisd(tilt_x_, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(tilt_y_, Eigen::Vector3d::UnitY());
  m->body_quat[4 * board_ + 0] = q.w();
  m->body_quat[4 * board_ + 1] = q.x();
  m->body_quat[4 * board_ + 2] = q.y();
  m->body_quat[4 * board_ + 3] = q.z();
  // Eraser on the table.
  const double spread = p.Get("position_spread_m");
  const int adr = m->jnt_qposadr[m->body_jntadr[eraser_]];
  d->qpos[adr + 0] = 0.45 + rng.Uniform(-spread, spread);
  d->qpos[adr + 1] = 0.25 + rng.Uniform(-spread, spread);
  eraser_xy0_ = Eigen::Vector2d(d->qpos[adr], d->qpos[adr + 1]);
  // The drawings: random straight marker strokes (3 mm wide) in the drawing area.
  InkBoard::Spec ink;
  ink.width = 2 * kBoardHx;
  ink.height = 2 * kBoardHy;
  ink.p_min = p.Get("p_min_Pa");
  ink.wear_to_erase = p.Get("wear_to_erase");
  ink_ = InkBoard(ink);
  strokes_.clear();
  const int n = static_cast<int>(std::lround(p.Get("strokes")));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a(rng.Uniform(kDrawX0, kDrawX1), rng.Uniform(kDrawY0, kDrawY1));
    const Eigen::Vector2d b(rng.Uniform(kDrawX0, kDrawX1), rng.Uniform(kDrawY0, kDrawY1));
    strokes_.emplace_back(a, b);
    ink_.DrawStroke(a, b, 0.0015);
  }
  ScaleLights(rng, m, p.Get("light_spread"));
}

void WhiteboardTask::Begin(const mjModel*, mjData*) {
  was_touching_ = lifted_ = false;
  first_contact_ = last_contact_ = rest_since_ = -1;
  wiped_m_ = window_sum_ = window_sq_ = max_force_ = 0;
  window_n_ = 0;
  windows_.clear();
  ink_version_ = 0;
}

void WhiteboardTask::Monitor(double t, const mjModel* m, const mjData* d) {
  // Felt-board contacts: total normal force and its centre of pressure.
  bool pad_touch = false, table_touch = false;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int g1 = c.geom1, g2 = c.geom2;
    const bool eraser1 = m->geom_bodyid[g1] == eraser_, eraser2 = m->geom_bodyid[g2] == eraser_;
    if (!eraser1 && !eraser2) continue;
    const int other = eraser1 ? g2 : g1;
    if (other == pad_left_ || other == pad_right_) pad_touch = true;
    if (m->geom_bodyid[other] == 0) table_touch = true;  // world geoms: the table
  }
  const sim::PairContact press = sim::ContactBetween(m, d, felt_, board_geom_, true);
  const double force = press.force;
  const Eigen::Vector3d moment = press.moment;
  const Eigen::Matrix3d Rb = sim::BodyPose(d, board_).linear();
  const Eigen::Vector3d pb = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * board_);
  const Eigen::Matrix3d Rf = sim::GeomPose(d, felt_).linear();
  const Eigen::Vector3d pf = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * felt_);
  const Eigen::Vector3d local = Rb.transpose() * (pf - pb);
  const Eigen::Vector2d pad(local.x() + kBoardHx, local.y() + kBoardHy);
  const bool touching = force > 0.0;
  if (touching) {
    if (first_contact_ < 0) first_contact_ = t;
    last_contact_ = t;
    const Eigen::Vector3d cop = Rf.transpose() * (moment / force - pf);
    const Eigen::Vector3d ax = Rb.transpose() * Rf.col(0);
    const double ds = was_touching_ ? (pad - last_pad_).norm() : 0.0;
    wiped_m_ += ds;
    const int before = ink_.inked_cells();
    ink_.Wipe(pad, std::atan2(ax.y(), ax.x()), hx_, hy_, force, ds, cop.head<2>());
    if (ink_.inked_cells() != before) ++ink_version_;
    max_force_ = std::max(max_force_, force);
  }
  was_touching_ = touching;
  last_pad_ = pad;
  window_sum_ += force;
  window_sq_ += force * force;
  if (++window_n_ == 100) {
    const double mean = window_sum_ / window_n_;
    windows_.push_back({t, mean, std::max(0.0, window_sq_ / window_n_ - mean * mean)});
    window_sum_ = 0;
    window_sq_ = 0;
    window_n_ = 0;
  }
  // Put back: lifted off the table once, then resting on it again, let go.
  const double z = d->xpos[3 * eraser_ + 2];
  if (z > 0.02) lifted_ = true;
  const double speed =
      Eigen::Map<const Eigen::Vector3d>(d->qvel + m->jnt_dofadr[m->body_jntadr[eraser_]]).norm();
  if (lifted_ && table_touch && !pad_touch && speed < 0.01 && first_contact_ >= 0) {
    if (rest_since_ < 0) rest_since_ = t;
  } else {
    rest_since_ = -1;
  }
}

bool WhiteboardTask::Done(double t) const { return rest_since_ >= 0 && t - rest_since_ > 0.5; }

void WhiteboardTask::PaintTextures(sim::TextureSink* sink) {
  if (ink_tex_ < 0 || sink == nullptr) return;
  const mjModel* m = sink->model();
  const int w = m->tex_width[ink_tex_], h = m->tex_height[ink_tex_];
  std::vector<unsigned char> rgb(static_cast<size_t>(3 * w * h));
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      // Texture columns run along the board's +x, rows from its +y edge down (checked with a
      // corner drawing in the third-person view).
      const int ix = c * ink_.nx() / w, iy = (h - 1 - r) * ink_.ny() / h;
      const bool ink = ink_.inked(ix, iy);
      unsigned char* px = &rgb[static_cast<size_t>(3 * (r * w + c))];
      px[0] = ink ? 200 : 247;
      px[1] = ink ? 30 : 247;
      px[2] = ink ? 35 : 247;
    }
  }
  sink->UploadTexture(ink_tex_, rgb.data());
}

void WhiteboardTask::Finish(const mjModel*, const mjData* d, EpisodeResult* r) {
  const double residual = ink_.residual_fraction();
  // Wiping: between the first and last felt contact, 0.5 s trimmed at each end (touch-down
  // and lift-off), in 0.1 s means.
  double sum = 0, sq = 0, var = 0, lo = 0;
  int n = 0;
  for (const Window& w : windows_) {
    if (first_contact_ < 0 || w.t < first_contact_ + 0.5 || w.t > last_contact_ - 0.5) continue;
    sum += w.force;
    sq += w.force * w.force;
    var += w.var;
    lo = n == 0 ? w.force : std::min(lo, w.force);
    ++n;
  }
  const double mean = n > 0 ? sum / n : 0.0;
  const Eigen::Vector2d xy(d->xpos[3 * eraser_], d->xpos[3 * eraser_ + 1]);
  const bool returned = rest_since_ >= 0 && (xy - eraser_xy0_).norm() < 0.03;
  r->metrics["residual_fraction"] = residual;
  r->metrics["success_at_5pct"] = residual <= 0.05 ? 1.0 : 0.0;
  r->metrics["success_at_50pct"] = residual <= 0.5 ? 1.0 : 0.0;
  r->metrics["mean_normal_force_N"] = mean;
  r->metrics["normal_force_sd_N"] = n > 0 ? std::sqrt(std::max(0.0, sq / n - mean * mean)) : 0.0;
  r->metrics["normal_force_osc_N"] = n > 0 ? std::sqrt(var / n) : 0.0;
  r->metrics["min_normal_force_N"] = n > 0 ? lo : 0.0;
  r->metrics["max_normal_force_N"] = max_force_;
  r->metrics["wiping_s"] = n > 0 ? 0.1 * n : 0.0;
  r->metrics["wiped_distance_m"] = wiped_m_;
  r->metrics["ink_cells"] = ink_.initial_cells();
  r->metrics["eraser_returned"] = returned ? 1.0 : 0.0;
  r->metrics["eraser_mass_kg"] = mass_;
  r->metrics["felt_friction"] = felt_friction_;
  r->metrics["board_height_offset_m"] = height_offset_;
  r->metrics["board_tilt_x_deg"] = tilt_x_ / kDeg;
  r->metrics["board_tilt_y_deg"] = tilt_y_ / kDeg;
  r->success = residual <= 0.05;
  if (first_contact_ < 0) {
    r->outcome = "no_contact";
    r->reason = "the eraser never touched the board";
  } else if (residual <= 0.05) {
    r->outcome = "erased";
    r->reason = "residual ink " + std::to_string(100 * residual) + " % (<= 5 %)";
  } else if (residual <= 0.5) {
    r->outcome = "partly_erased";
    r->reason = "residual ink " + std::to_string(100 * residual) + " % (> 5 %)";
  } else {
    r->outcome = "not_erased";
    r->reason = "residual ink " + std::to_string(100 * residual) + " % (> 50 %)";
  }
}

}  // namespace omniumi::tasks
