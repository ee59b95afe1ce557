#pragma once
// Health of the gripper's motor stream, shared with the hardware: each encoder reading and each
// motor-current reading is checked before the position loop, the hub or the grasp-force estimate
// uses it, and a reading that fails a check is not used. The faults it detects are the ones a
// gripper motor and its driver show in the field:
//   non-finite  a NaN or an infinity in the angle, velocity, width or current
//   jump        (encoder) the angle is more than jump_margin_rad (plus drift_rad_per_s times the
//               time since the last good reading) away from the last good angle carried forward
//               by the driver's velocity readings (trapezoidal): a glitch (a burst of false
//               counts, a bad read of an absolute encoder) moves the angle and not the velocity.
//               The reading that comes back within reach is used again; an offset that stays is
//               accepted once the drift allowance covers it.
//   spike       (current) the measured current is more than spike_current_A away from the
//               current the driver was commanded: a current-loop driver tracks its command to
//               within its noise, so a reading off it is not the motor's current. A real load
//               shows in the command the position loop computes, never apart from it.
// Every check is allocation-, exception- and clock-free: time comes in with the reading.

#include <cstdint>

#include "core/status.h"
#include "hal/types.h"
#include "sensors/wrench_monitor.h"

namespace omniumi::sensors {

class GripperMonitor {
 public:
  struct Spec {
    // Integrating the velocity at 1 kHz misses the angle by at most 0.006 rad per reading in the
    // twin (impacts at up to 95 rad/s included).
    double jump_margin_rad = 0.1;
    double drift_rad_per_s = 1.0;
    double spike_current_A = 0.5;   // the driver's tracking error it never exceeds (50 noise sd)
    double width_per_rad = 0.0125;  // the finger opening closes by this per motor radian (r_g)
  };
  // core::UserError for a spec that cannot work (non-positive or non-finite values).
  explicit GripperMonitor(const Spec& spec);

  // Checks one encoder reading (angle, velocity, width). Returns its faults (kFaultNone: use
  // it); *good is then the reading, otherwise the last good one carried forward by the velocity
  // readings since (dead reckoning: angle and width; the new stamp and, when finite, velocity).
  std::uint32_t CheckEncoder(const hal::GripperState& reading, hal::GripperState* good);
  // Checks one current reading against the current last commanded. Returns its faults; *good is
  // the reading when it passes, otherwise it keeps the last good one.
  std::uint32_t CheckCurrent(double measured, double commanded, double* good);

  // Faults seen so far, each bit set once it occurred (for the episode record).
  [[nodiscard]] std::uint32_t seen() const { return seen_; }
  void Reset();

 private:
  Spec spec_;
  bool have_encoder_ = false;
  hal::GripperState last_{};  // the last good reading
  double predicted_ = 0.0;    // its angle carried forward by the velocities read since
  double prev_stamp_ = 0.0, prev_velocity_ = 0.0;  // the last finite reading's
  double last_current_ = 0.0;
  std::uint32_t seen_ = kFaultNone;
};

}  // namespace omniumi::sensors
