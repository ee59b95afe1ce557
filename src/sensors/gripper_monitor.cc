#include "sensors/gripper_monitor.h"

#include <cmath>
#include <string>

namespace omniumi::sensors {

GripperMonitor::GripperMonitor(const Spec& spec) : spec_(spec) {
  const auto positive = [](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw core::UserError(std::string("gripper monitor: ") + what +
                            " must be a finite number > 0");
  };
  positive(spec.jump_margin_rad, "jump_margin_rad");
  if (!(spec.drift_rad_per_s >= 0.0) || !std::isfinite(spec.drift_rad_per_s))
    throw core::UserError("gripper monitor: drift_rad_per_s must be a finite number >= 0");
  positive(spec.spike_current_A, "spike_current_A");
  positive(spec.width_per_rad, "width_per_rad");
}

void GripperMonitor::Reset() {
  have_encoder_ = false;
  last_ = hal::GripperState{};
  predicted_ = prev_stamp_ = prev_velocity_ = 0.0;
  last_current_ = 0.0;
  seen_ = kFaultNone;
}

std::uint32_t GripperMonitor::CheckEncoder(const hal::GripperState& r, hal::GripperState* good) {
  std::uint32_t f = kFaultNone;
  if (!std::isfinite(r.motor_angle) || !std::isfinite(r.motor_velocity) ||
      !std::isfinite(r.width) || !std::isfinite(r.stamp)) {
    f = kFaultNonFinite;
  } else if (have_encoder_) {
    predicted_ += 0.5 * (prev_velocity_ + r.motor_velocity) * (r.stamp - prev_stamp_);
    const double reach =
        spec_.jump_margin_rad + spec_.drift_rad_per_s * std::abs(r.stamp - last_.stamp);
    if (std::abs(r.motor_angle - predicted_) > reach) f = kFaultJump;
  }
  if (f != kFaultNonFinite) {
    prev_stamp_ = r.stamp;
    prev_velocity_ = r.motor_velocity;
  }
  if (f == kFaultNone) {
    last_ = r;
    predicted_ = r.motor_angle;
    have_encoder_ = true;
    *good = r;
  } else {
    seen_ |= f;
    *good = last_;
    good->motor_angle = predicted_;
    good->width = last_.width - spec_.width_per_rad * (predicted_ - last_.motor_angle);
    if (f != kFaultNonFinite) {
      good->stamp = r.stamp;
      good->motor_velocity = r.motor_velocity;
    }
  }
  return f;
}

std::uint32_t GripperMonitor::CheckCurrent(double measured, double commanded, double* good) {
  std::uint32_t f = kFaultNone;
  if (!std::isfinite(measured)) {
    f = kFaultNonFinite;
  } else if (std::isfinite(commanded) && std::abs(measured - commanded) > spec_.spike_current_A) {
    f = kFaultSpike;
  }
  if (f == kFaultNone) {
    last_current_ = measured;
  } else {
    seen_ |= f;
  }
  *good = last_current_;
  return f;
}

}  // namespace omniumi::sensors
