#include "hal/replay.h"

namespace omniumi::hal {

namespace {
Status Before(double t) {
  (void)t;
  return Status(core::StatusCode::kUnavailable, "replay: no sample at or before this time");
}
}  // namespace

Status ReplayForceTorqueSensor::Read(double t, WrenchSample* sample) {
  const long i = LatestAtOrBefore(log_.ft, t, &cursor_);
  if (i < 0) return Before(t);
  *sample = log_.ft[static_cast<std::size_t>(i)];
  return Status::Ok();
}

Status ReplayPoseTracker::Read(double t, PoseSample* sample) {
  const long i = LatestAtOrBefore(log_.ft_pose, t, &cursor_);
  if (i < 0) return Before(t);
  *sample = log_.ft_pose[static_cast<std::size_t>(i)];
  return Status::Ok();
}

Status ReplayGripper::Read(double t, GripperState* state) {
  const long i = LatestAtOrBefore(log_.gripper, t, &cursor_);
  if (i < 0) return Before(t);
  *state = log_.gripper[static_cast<std::size_t>(i)];
  return Status::Ok();
}

}  // namespace omniumi::hal
