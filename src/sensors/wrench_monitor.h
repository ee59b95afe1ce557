#pragma once
// Health of the 6-axis F/T stream, shared with the hardware: each raw reading is checked before
// it reaches WrenchCompensator, and a reading that fails a check is not to be used. The faults
// it detects are the ones an F/T transducer and its hub show in the field:
//   stale       the stamp has not advanced for more than stale_after_s (dropout: the driver
//               repeats its last packet, or nothing arrives)
//   non-finite  a NaN or an infinity in any axis
//   saturated   an axis at or beyond saturation_fraction of its rated range (the reading is
//               clipped, so the load is unknown)
//   stuck       every axis bit-identical for stuck_samples readings in a row (a live
//               transducer always has some noise in its last bits)
//   jump        a step between consecutive readings above jump_force / jump_torque after
//               which the level stays shifted: the mean of the jump_confirm_samples readings
//               from the step on is more than half the threshold away from the mean of as many
//               readings before it (a bias jump). An impact's spike, which comes back, is not one;
//               the flag comes on the reading that confirms it. A bias jump smaller than the
//               threshold cannot be told from a load change on the stream alone.
// Check() is allocation-, exception- and clock-free: time comes in with the reading.

#include <array>
#include <cstdint>

#include "core/rotation.h"
#include "core/status.h"

namespace omniumi::sensors {

using core::Vector6d;

// Bits of a device's fault word (also used by the other device monitors).
enum DeviceFault : std::uint32_t {
  kFaultNone = 0,
  kFaultStale = 1u << 0,
  kFaultNonFinite = 1u << 1,
  kFaultSaturated = 1u << 2,
  kFaultStuck = 1u << 3,
  kFaultJump = 1u << 4,
  kFaultSpike = 1u << 5,  // a reading off what the device was told to do (gripper current)
};
inline constexpr int kDeviceFaultBits = 6;

// The first fault of a fault word, as a static string ("" for none): for records and messages.
const char* DeviceFaultName(std::uint32_t faults);

class WrenchMonitor {
 public:
  struct Spec {
    double stale_after_s = 0.005;  // five periods at 1 kHz
    // Rated range per axis (N, N m); an axis of range 0 is not checked for saturation.
    Vector6d range = Vector6d::Zero();
    double saturation_fraction = 0.999;
    int stuck_samples = 50;
    double jump_force = 50.0;       // N between consecutive readings
    double jump_torque = 5.0;       // N m between consecutive readings
    int jump_confirm_samples = 20;  // 1 .. kMaxConfirm
  };
  static constexpr int kMaxConfirm = 64;
  // core::UserError for a spec that cannot work (non-positive times, counts or thresholds).
  explicit WrenchMonitor(const Spec& spec);

  // Checks one reading taken at `stamp`, read at loop time `t`. Returns the reading's faults
  // (kFaultNone: use it); the status is kFault with the first fault's name when there is one.
  core::Status Check(double t, double stamp, const Vector6d& w, std::uint32_t* faults);

  // Faults seen so far, each bit set once it occurred (for the episode record).
  [[nodiscard]] std::uint32_t seen() const { return seen_; }
  [[nodiscard]] std::int64_t faulty_readings() const { return faulty_; }
  void Reset();

 private:
  Spec spec_;
  bool have_prev_ = false;
  double last_new_stamp_ = 0.0;  // stamp of the last reading that advanced
  double t_last_new_ = 0.0;      // loop time it arrived
  Vector6d prev_ = Vector6d::Zero();
  int same_count_ = 0;
  // The last jump_confirm_samples used readings (a ring) and their sum; a step under
  // confirmation: the mean before it and the sum of the readings since.
  std::array<Vector6d, kMaxConfirm> ring_{};
  int ring_n_ = 0, ring_at_ = 0;
  Vector6d ring_sum_ = Vector6d::Zero();
  bool jump_pending_ = false;
  int jump_n_ = 0;
  Vector6d jump_pre_ = Vector6d::Zero(), jump_sum_ = Vector6d::Zero();
  std::uint32_t seen_ = kFaultNone;
  std::int64_t faulty_ = 0;
};

}  // namespace omniumi::sensors
