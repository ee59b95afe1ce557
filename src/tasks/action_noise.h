#pragma once
// Perturbed execution for collecting demonstrations with recoveries (DART, Laskey et al. 2017):
// the executed action is the demonstrator's plus a slowly varying offset, while the dataset keeps
// the demonstrator's command as the label. Each channel's offset is an Ornstein-Uhlenbeck process
// (stationary standard deviation sigma, correlation time tau_s) sampled once per control period,
// so the state drifts off the demonstrated path and the demonstrator's reaction to that drift is
// what the learner sees. Deterministic per (noise seed, episode seed).

#include <cstdint>

#include "core/rng.h"
#include "tasks/action.h"

namespace omniumi::tasks {

struct ActionNoiseConfig {
  double pos_sigma_m = 0.0;    // TCP target position, each axis of the start frame
  double rot_sigma_rad = 0.0;  // TCP target rotation, each axis of a rotation vector
  double width_sigma_m = 0.0;  // commanded gripper width (the result is kept in [0, 0.1] m)
  double tau_s = 0.5;          // correlation time of the offsets
  std::uint64_t seed = 0;      // noise stream, mixed with the episode seed

  [[nodiscard]] bool enabled() const {
    return pos_sigma_m > 0.0 || rot_sigma_rad > 0.0 || width_sigma_m > 0.0;
  }
  // "" or what is wrong (negative or non-finite sigma, tau_s not positive).
  [[nodiscard]] std::string Check() const;
};

class ActionNoise {
 public:
  ActionNoise(const ActionNoiseConfig& c, std::uint64_t episode_seed, double control_hz);
  // The action to execute for the demonstrator's `a`, advancing the offsets by one period.
  Action Apply(const Action& a);

 private:
  ActionNoiseConfig c_;
  core::Rng rng_;
  double keep_ = 0.0, fresh_ = 0.0;  // OU step: x' = keep x + fresh sigma n
  Eigen::Vector3d pos_ = Eigen::Vector3d::Zero(), rot_ = Eigen::Vector3d::Zero();
  double width_ = 0.0;
  bool started_ = false;
};

}  // namespace omniumi::tasks
