#include "hal/replay.h"

namespace omniumi::hal {

namespace {

template <typename Sample>
Status ReadLatest(const std::vector<Sample>& samples, double t, std::size_t* cursor, Sample* out) {
  const long i = LatestAtOrBefore(samples, t, cursor);
  if (i < 0) return Status(core::StatusCode::kUnavailable, "replay: no sample at or before t");
  *out = samples[static_cast<std::size_t>(i)];
  return Status::Ok();
}

}  // namespace

Status ReplayForceTorqueSensor::Read(double t, WrenchSample* sample) {
  return ReadLatest(samples_, t, &cursor_, sample);
}

Status ReplayPoseTracker::Read(double t, PoseSample* sample) {
  return ReadLatest(samples_, t, &cursor_, sample);
}

Status ReplayArm::Read(double t, ArmState* state) {
  return ReadLatest(states_, t, &cursor_, state);
}

Status ReplayGripper::Read(double t, GripperState* state) {
  return ReadLatest(states_, t, &cursor_, state);
}

}  // namespace omniumi::hal
