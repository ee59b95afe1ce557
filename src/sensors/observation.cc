#include "sensors/observation.h"

namespace omniumi::sensors {

const char* ModalityName(int modality) {
  switch (modality) {
    case kWrench:
      return "wrench";
    case kGripper:
      return "gripper";
    case kTactileLeft:
      return "tactile_left";
    case kTactileRight:
      return "tactile_right";
    case kTrajectory:
      return "trajectory";
    default:
      return "?";
  }
}

ObservationAssembler::ObservationAssembler(const Spec& spec, std::uint64_t seed,
                                           std::uint64_t episode)
    : wrench_(spec.links[kWrench], seed, episode, "hub_wrench"),
      gripper_(spec.links[kGripper], seed, episode, "hub_gripper"),
      tactile_l_(spec.links[kTactileLeft], seed, episode, "hub_tactile_left"),
      tactile_r_(spec.links[kTactileRight], seed, episode, "hub_tactile_right"),
      pose_(spec.links[kTrajectory], seed, episode, "hub_trajectory"),
      bursts_(spec.bursts, seed, episode),
      max_age_s_(spec.max_age_s) {}

void ObservationAssembler::PushPose(double t, const Eigen::Isometry3d& T_world_tcp) {
  if (!has_start_) {
    start_inv_ = T_world_tcp.inverse();
    has_start_ = true;
  }
  pose_.Push(t, start_inv_ * T_world_tcp, bursts_.Delay(t));
}

namespace {
template <typename Link, typename T>
void Take(const Link& link, double t, double max_age, T* out, ModalityStatus* s) {
  s->received = link.sent() - link.dropped();
  s->dropped = link.dropped();
  if (const auto* slot = link.Latest(t)) {
    *out = slot->value;
    s->valid = true;
    s->stamp = slot->t_sample;
    s->age = t - slot->t_sample;
  } else {
    s->valid = false;
  }
  s->faults = Freshness(t, s->valid, s->stamp, max_age);
}
}  // namespace

void ObservationAssembler::Assemble(double t, ObservationFrame* f) const {
  f->t = t;
  Take(wrench_, t, max_age_s_[kWrench], &f->wrench, &f->status[kWrench]);
  Take(gripper_, t, max_age_s_[kGripper], &f->gripper, &f->status[kGripper]);
  Take(tactile_l_, t, max_age_s_[kTactileLeft], &f->tactile_left, &f->status[kTactileLeft]);
  Take(tactile_r_, t, max_age_s_[kTactileRight], &f->tactile_right, &f->status[kTactileRight]);
  Take(pose_, t, max_age_s_[kTrajectory], &f->tcp_relative, &f->status[kTrajectory]);
}

}  // namespace omniumi::sensors
