#pragma once
// Replay backend: device drivers that play a recorded log (the twin's `omniumi record` raw/
// group, or a hardware log in the same layout) through the hal interfaces, so that the shared
// sensor models (wrench compensation, grasp force) run on it without MuJoCo. Read(t) returns
// the latest sample stamped at or before t; before the first it returns kUnavailable.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "hal/devices.h"

namespace omniumi::hal {

// Raw readings at the devices' own rates, each stamped.
struct DeviceLog {
  std::vector<WrenchSample> ft;       // raw F/T readings (sensor frame)
  std::vector<PoseSample> ft_pose;    // sensor pose (world) at each F/T reading
  std::vector<GripperState> gripper;  // motor current (as measured), velocity, width
};

// The sample index for time t in stamps that only grow, moving a cursor forward (time never
// goes back in a replay). An earlier t, or a jump far ahead, is found by bisection, so the cost
// stays O(log n) a call whatever order t comes in. -1 before the first sample.
template <typename Sample>
long LatestAtOrBefore(const std::vector<Sample>& s, double t, std::size_t* cursor) {
  if (s.empty() || t < s.front().stamp) return -1;
  if (*cursor >= s.size() || s[*cursor].stamp > t) *cursor = 0;
  for (int steps = 0; *cursor + 1 < s.size() && s[*cursor + 1].stamp <= t; ++steps) {
    if (steps == 8) {
      const auto it = std::upper_bound(s.begin() + static_cast<long>(*cursor), s.end(), t,
                                       [](double v, const Sample& x) { return v < x.stamp; });
      *cursor = static_cast<std::size_t>(it - s.begin()) - 1;
      break;
    }
    ++*cursor;
  }
  return static_cast<long>(*cursor);
}

// Each driver plays one stream of samples (not copied: the vector must outlive it), such as a
// DeviceLog's ft, ft_pose or gripper.
class ReplayForceTorqueSensor final : public ForceTorqueSensor {
 public:
  explicit ReplayForceTorqueSensor(const std::vector<WrenchSample>& samples) : samples_(samples) {}
  Status Read(double t, WrenchSample* sample) override;

 private:
  const std::vector<WrenchSample>& samples_;
  std::size_t cursor_ = 0;
};

class ReplayPoseTracker final : public PoseTracker {
 public:
  explicit ReplayPoseTracker(const std::vector<PoseSample>& samples) : samples_(samples) {}
  Status Read(double t, PoseSample* sample) override;

 private:
  const std::vector<PoseSample>& samples_;
  std::size_t cursor_ = 0;
};

// An arm's recorded joint states; commands are not replayed: Write accepts them and does
// nothing (the caller compares them with the recording).
class ReplayArm final : public Arm {
 public:
  explicit ReplayArm(const std::vector<ArmState>& states) : states_(states) {}
  [[nodiscard]] int dof() const override {
    return states_.empty() ? 0 : static_cast<int>(states_.front().q.size());
  }
  Status Read(double t, ArmState* state) override;
  Status Write(double, const ArmCommand&) override { return Status::Ok(); }

 private:
  const std::vector<ArmState>& states_;
  std::size_t cursor_ = 0;
};

// Commands are not replayed: Write accepts them and does nothing.
class ReplayGripper final : public Gripper {
 public:
  explicit ReplayGripper(const std::vector<GripperState>& states) : states_(states) {}
  Status Read(double t, GripperState* state) override;
  Status Write(double, const GripperCommand&) override { return Status::Ok(); }

 private:
  const std::vector<GripperState>& states_;
  std::size_t cursor_ = 0;
};

}  // namespace omniumi::hal
