#include "sensors/wrench_monitor.h"

#include <cmath>
#include <string>

namespace omniumi::sensors {

const char* DeviceFaultName(std::uint32_t faults) {
  if (faults & kFaultStale) return "stale";
  if (faults & kFaultNonFinite) return "non-finite";
  if (faults & kFaultSaturated) return "saturated";
  if (faults & kFaultStuck) return "stuck";
  if (faults & kFaultJump) return "jump";
  if (faults & kFaultSpike) return "spike";
  return "";
}

WrenchMonitor::WrenchMonitor(const Spec& spec) : spec_(spec) {
  const auto bad = [](const std::string& what) { throw core::UserError("F/T monitor: " + what); };
  if (!(spec.stale_after_s > 0.0) || !std::isfinite(spec.stale_after_s))
    bad("stale_after_s must be a finite number > 0");
  if (!(spec.saturation_fraction > 0.0 && spec.saturation_fraction <= 1.0))
    bad("saturation_fraction must be in (0, 1]");
  if (spec.stuck_samples < 2) bad("stuck_samples must be >= 2");
  if (!(spec.jump_force > 0.0) || !(spec.jump_torque > 0.0))
    bad("jump_force and jump_torque must be > 0");
  if (spec.jump_confirm_samples < 1 || spec.jump_confirm_samples > kMaxConfirm)
    bad("jump_confirm_samples must be in [1, " + std::to_string(kMaxConfirm) + "]");
  for (int i = 0; i < 6; ++i)
    if (!(spec.range[i] >= 0.0) || !std::isfinite(spec.range[i]))
      bad("range must be finite numbers >= 0");
}

void WrenchMonitor::Reset() {
  have_prev_ = false;
  same_count_ = 0;
  jump_pending_ = false;
  ring_n_ = ring_at_ = 0;
  ring_sum_.setZero();
  seen_ = kFaultNone;
  faulty_ = 0;
}

core::Status WrenchMonitor::Check(double t, double stamp, const Vector6d& w,
                                  std::uint32_t* faults) {
  std::uint32_t f = kFaultNone;
  const bool finite = w.allFinite() && std::isfinite(stamp);
  const bool advanced = !have_prev_ || stamp > last_new_stamp_;
  if (!finite) f |= kFaultNonFinite;
  if (advanced && finite) {
    last_new_stamp_ = stamp;
    t_last_new_ = t;
  } else if (have_prev_ && t - t_last_new_ > spec_.stale_after_s) {
    f |= kFaultStale;
  }
  if (finite) {
    for (int i = 0; i < 6; ++i)
      if (spec_.range[i] > 0.0 && std::abs(w[i]) >= spec_.saturation_fraction * spec_.range[i])
        f |= kFaultSaturated;
    if (have_prev_ && advanced) {
      same_count_ = (w.array() == prev_.array()).all() ? same_count_ + 1 : 0;
      if (same_count_ + 1 >= spec_.stuck_samples) f |= kFaultStuck;
      if (jump_pending_) {
        jump_sum_ += w;
        if (++jump_n_ == spec_.jump_confirm_samples) {
          const Vector6d shift = jump_sum_ / jump_n_ - jump_pre_;
          if (shift.head<3>().norm() > 0.5 * spec_.jump_force ||
              shift.tail<3>().norm() > 0.5 * spec_.jump_torque)
            f |= kFaultJump;
          jump_pending_ = false;
        }
      } else if ((w.head<3>() - prev_.head<3>()).norm() > spec_.jump_force ||
                 (w.tail<3>() - prev_.tail<3>()).norm() > spec_.jump_torque) {
        jump_pending_ = true;
        jump_pre_ = ring_sum_ / ring_n_;  // ring_n_ >= 1: prev_ is in it
        jump_sum_ = w;
        jump_n_ = 1;
      }
    }
    if (advanced) {
      prev_ = w;
      have_prev_ = true;
      // The window of the last readings, for the level before a step.
      if (ring_n_ == spec_.jump_confirm_samples) {
        ring_sum_ -= ring_[static_cast<std::size_t>(ring_at_)];
      } else {
        ++ring_n_;
      }
      ring_[static_cast<std::size_t>(ring_at_)] = w;
      ring_sum_ += w;
      ring_at_ = (ring_at_ + 1) % spec_.jump_confirm_samples;
    }
  }
  *faults = f;
  seen_ |= f;
  if (f == kFaultNone) return core::Status::Ok();
  ++faulty_;
  return {core::StatusCode::kFault, DeviceFaultName(f)};
}

}  // namespace omniumi::sensors
