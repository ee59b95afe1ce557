#include "tasks/metrics.h"

#include <algorithm>
#include <cmath>

namespace omniumi::tasks {

void GraspTracker::Update(const Tick& k) {
  if (k.left) left_seen_ = k.t;
  if (k.right) right_seen_ = k.t;
  touching_ = k.left || k.right;
  const bool both = k.t - left_seen_ <= grace_ && k.t - right_seen_ <= grace_;
  if (both) {
    if (both_since_ < 0) both_since_ = k.t;
  } else {
    both_since_ = -1.0;
  }
  if (!established_ && both_since_ >= 0 && k.t - both_since_ >= establish_) {
    established_ = true;
    axial0_ = k.axial;
  }
  if (!established_ || ended()) return;
  if (touching_) {
    slip_ = std::max(slip_, std::abs(k.axial - axial0_));
    none_since_ = -1.0;
    return;
  }
  if (none_since_ < 0) {
    none_since_ = k.t;
    zone_at_letting_go_ = k.in_set_down_zone;  // where the object was when the pads let go
  }
  if (k.t - none_since_ >= grace_) {
    ended_at_ = none_since_;
    lost_ = !zone_at_letting_go_;
  }
}

CupOutcome ClassifyCupRelease(double inner_dz, double outer_dz, double drop_distance) {
  const bool inner = inner_dz < -drop_distance, outer = outer_dz < -drop_distance;
  if (outer) return {false, "both_dropped"};  // the inner cannot stay in a fallen outer cup
  if (inner) return {true, "selective_release"};
  return {false, "both_retained"};
}

}  // namespace omniumi::tasks
