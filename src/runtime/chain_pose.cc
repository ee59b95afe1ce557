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

bool ChainPose::Nearest(double t) {
  if (n_ == 0) return false;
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
  return true;
}

hal::Status ChainPose::Read(double t, hal::PoseSample* sample) {
  sample->stamp = t;
  sample->valid = Nearest(t);
  if (sample->valid) sample->pose = spec_.T_world_base * kin_.tip_pose * spec_.T_tip_frame;
  return hal::Status::Ok();
}

bool ChainPose::ReadInBase(double t, Eigen::Isometry3d* T_base_frame) {
  if (!Nearest(t)) return false;
  *T_base_frame = kin_.tip_pose * spec_.T_tip_frame;
  return true;
}

}  // namespace omniumi::runtime
