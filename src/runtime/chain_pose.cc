#include "runtime/chain_pose.h"

#include <cmath>

namespace omniumi::runtime {

ChainPose::ChainPose(const control::RobotModel& chain, const Spec& spec)
    : chain_(chain), spec_(spec), kin_(chain_) {
  for (auto& q : q_) q.setZero(chain_.nq());
}

void ChainPose::Push(const hal::ArmState& state) {
  const auto k = static_cast<std::size_t>(next_);
  stamp_[k] = state.stamp;
  q_[k] = state.q;  // the same size every time: no allocation
  next_ = (next_ + 1) % kKept;
  if (n_ < kKept) ++n_;
}

hal::Status ChainPose::Read(double t, hal::PoseSample* sample) {
  sample->stamp = t;
  sample->valid = false;
  if (n_ == 0) return hal::Status::Ok();
  // The nearest kept reading, the newer one on a tie.
  const double want = t - spec_.lag_s;
  std::size_t best = 0;
  double best_gap = -1.0;
  for (int i = 1; i <= n_; ++i) {
    const auto k = static_cast<std::size_t>((next_ - i + kKept) % kKept);
    const double gap = std::abs(stamp_[k] - want);
    if (best_gap < 0.0 || gap < best_gap) {
      best = k;
      best_gap = gap;
    }
  }
  control::ForwardKinematics(chain_, kin_, q_[best]);
  sample->pose = spec_.T_world_base * kin_.tip_pose * spec_.T_tip_frame;
  sample->valid = true;
  return hal::Status::Ok();
}

}  // namespace omniumi::runtime
