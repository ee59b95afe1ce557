#include "runtime/gripper_stack.h"

#include <cmath>
#include <cstddef>

#include "runtime/control_log.h"

namespace omniumi::runtime {

GripperStack::GripperStack(hal::Gripper* gripper, const Spec& spec)
    : gripper_(gripper), spec_(spec), controller_(spec.controller), monitor_(spec.monitor) {}

void GripperStack::SetWidth(double width) {
  width_ = width;
  if (log_ != nullptr) log_->widths.push_back({scheduler_ ? scheduler_->ticks() : 0, width});
}

void GripperStack::Register(Scheduler* s) {
  scheduler_ = s;
  s->Add("gripper.read", Stage::kRead, spec_.rate_hz, [this](double t, double) {
    const hal::Status st = gripper_->Read(t, &raw_);
    if (log_ != nullptr) log_->gripper.push_back(raw_);
    // A reading the monitor does not pass is not used: the loop keeps the last good one.
    (void)monitor_.CheckEncoder(raw_, &state_);
    return st;
  });
  s->Add("gripper.position", Stage::kUpdate, spec_.rate_hz, [this](double t, double) {
    const auto k =
        static_cast<std::size_t>(std::floor(t / spec_.cycle_period_s)) % spec_.width_cycle_m.size();
    const double w = width_ ? *width_ : spec_.width_cycle_m[k];
    controller_.SetTarget((spec_.width_open - w) / spec_.r_g);
    return controller_.Update(t, state_, &command_);
  });
  s->Add("gripper.write", Stage::kWrite, spec_.rate_hz, [this](double t, double) {
    if (log_ != nullptr) log_->gripper_current.push_back(command_.motor_current);
    return gripper_->Write(t, command_);
  });
}

}  // namespace omniumi::runtime
