#include "tasks/action_noise.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace omniumi::tasks {

std::string ActionNoiseConfig::Check() const {
  const auto bad = [](double v) { return !std::isfinite(v) || v < 0.0; };
  if (bad(pos_sigma_m)) return "position sigma must be finite and >= 0";
  if (bad(rot_sigma_rad)) return "rotation sigma must be finite and >= 0";
  if (bad(width_sigma_m)) return "width sigma must be finite and >= 0";
  if (!std::isfinite(tau_s) || tau_s <= 0.0) return "correlation time must be finite and > 0";
  return "";
}

ActionNoise::ActionNoise(const ActionNoiseConfig& c, std::uint64_t episode_seed, double control_hz)
    : c_(c), rng_(c.seed, episode_seed, "action_noise") {
  const double dt = 1.0 / (control_hz > 0.0 ? control_hz : 10.0);
  keep_ = std::exp(-dt / c_.tau_s);
  fresh_ = std::sqrt(1.0 - keep_ * keep_);
}

Action ActionNoise::Apply(const Action& a) {
  const auto draw3 = [this](double sigma) {
    return Eigen::Vector3d(rng_.Normal(0.0, sigma), rng_.Normal(0.0, sigma),
                           rng_.Normal(0.0, sigma));
  };
  if (!started_) {  // start from the stationary distribution
    pos_ = draw3(c_.pos_sigma_m);
    rot_ = draw3(c_.rot_sigma_rad);
    width_ = rng_.Normal(0.0, c_.width_sigma_m);
    started_ = true;
  } else {
    pos_ = keep_ * pos_ + fresh_ * draw3(c_.pos_sigma_m);
    rot_ = keep_ * rot_ + fresh_ * draw3(c_.rot_sigma_rad);
    width_ = keep_ * width_ + fresh_ * rng_.Normal(0.0, c_.width_sigma_m);
  }
  Action out = a;
  out.d += pos_;
  if (c_.rot_sigma_rad > 0.0) out.r6d = core::ToRot6d(core::ExpSO3(rot_) * core::FromRot6d(a.r6d));
  out.w_g = std::clamp(a.w_g + width_, 0.0, 0.1);
  return out;
}

}  // namespace omniumi::tasks
