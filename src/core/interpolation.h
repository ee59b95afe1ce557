#pragma once
// Time scalings shared by the tools that script motions (gain-tuning evaluators, the handheld
// demonstrations). Pose interpolation for the policy executor is runtime::InterpolatePose.

#include <algorithm>

namespace omniumi::core {

// The minimum-jerk time scaling 10 s^3 - 15 s^4 + 6 s^5 of s clamped to [0, 1]: 0 -> 0, 1 -> 1,
// with zero velocity and acceleration at both ends.
inline double MinJerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

}  // namespace omniumi::core
