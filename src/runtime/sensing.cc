#include "runtime/sensing.h"

namespace omniumi::runtime {

SensingPipeline::SensingPipeline(const SensingDevices& devices, const Spec& spec)
    : dev_(devices),
      spec_(spec),
      compensator_(spec.compensator),
      grasp_(spec.grasp),
      assembler_(spec.hub, spec.seed, spec.episode),
      monitor_(spec.ft_monitor),
      gripper_monitor_(spec.gripper_monitor) {
  tare_done_ = spec.tare_seconds <= 0.0;
  if (spec_.log != nullptr) {
    spec_.log->compensator = compensator_.spec();
    spec_.log->grasp = grasp_.spec();
    spec_.log->gripper_monitor = spec.gripper_monitor;
  }
}

void SensingPipeline::Register(Scheduler* s, const Rates& r) {
  s->Add("sensing.ft", Stage::kRead, r.ft_hz, [this](double t, double) { return ReadFt(t); });
  s->Add("sensing.gripper", Stage::kRead, r.gripper_hz,
         [this](double t, double) { return ReadGripper(t); });
  s->Add("sensing.tactile", Stage::kRead, r.tactile_hz,
         [this](double t, double) { return ReadTactile(t); });
  s->Add("sensing.tracker", Stage::kRead, r.tracker_hz,
         [this](double t, double) { return ReadTracker(t); });
}

core::Status SensingPipeline::ReadFt(double t) {
  (void)dev_.ft->Read(t, &w_);
  // Health first: a reading that is stale, non-finite or stuck is not used (the wrench holds
  // its last value and its age grows); a saturated one or a jump is used and flagged. These
  // are device faults, counted apart from the controllers' (the status stays OK).
  (void)monitor_.Check(t, w_.stamp, w_.w, &ft_faults_);
  for (std::size_t b = 0; b < ft_fault_counts_.size(); ++b)
    if (ft_faults_ & (1u << b)) ++ft_fault_counts_[b];
  constexpr std::uint32_t kUnusable =
      sensors::kFaultStale | sensors::kFaultNonFinite | sensors::kFaultStuck;
  ft_streak_.Update(t, ft_faults_ & kUnusable, spec_.ft_stop_after_s);
  if (ft_faults_ & kUnusable) return core::Status::Ok();
  // The sensor's orientation: the robot's FK or the tracker on hardware, the site in the twin.
  // Without one the reading cannot be compensated and is not used.
  (void)dev_.ft_pose->Read(t, &pose_);
  if (!pose_.valid) return core::Status::Ok();
  const Eigen::Matrix3d R = pose_.pose.linear();
  if (!tare_done_) {
    sensors::PayloadParams unbiased = compensator_.spec().payload;
    unbiased.force_bias.setZero();
    unbiased.torque_bias.setZero();
    tare_sum_ += w_.w - sensors::PayloadWrench(unbiased, R, compensator_.spec().g_world);
    ++tare_n_;
    if (t + 1e-9 >= spec_.tare_seconds) {
      const core::Vector6d bias = tare_sum_ / static_cast<double>(tare_n_);
      unbiased.force_bias = bias.head<3>();
      unbiased.torque_bias = bias.tail<3>();
      compensator_.SetPayload(unbiased);
      if (spec_.log != nullptr) spec_.log->compensator = compensator_.spec();
      tare_done_ = true;
    }
    assembler_.PushWrench(t, core::Vector6d::Zero());
    return core::Status::Ok();
  }
  core::Vector6d w_ee;
  const core::Status s = compensator_.Update(R, w_.w, &w_ee);
  assembler_.PushWrench(t, w_ee);
  if (spec_.log != nullptr) {
    hal::WrenchSample raw = w_;
    raw.stamp = t;
    hal::PoseSample pose = pose_;
    pose.stamp = t;
    spec_.log->raw.ft.push_back(raw);
    spec_.log->raw.ft_pose.push_back(pose);
    spec_.log->wrench_ee.push_back(w_ee);
  }
  return s;
}

core::Status SensingPipeline::ReadGripper(double t) {
  (void)dev_.gripper->Read(t, &g_raw_);
  // Health first: an encoder reading or a current the monitor does not pass is not used (the
  // last good one holds); these are device faults, counted apart from the controllers' (the
  // status stays OK).
  double i = 0.0;
  gripper_faults_ = gripper_monitor_.CheckEncoder(g_raw_, &g_) |
                    gripper_monitor_.CheckCurrent(g_raw_.motor_current, g_raw_.current_command, &i);
  for (std::size_t b = 0; b < gripper_fault_counts_.size(); ++b)
    if (gripper_faults_ & (1u << b)) ++gripper_fault_counts_[b];
  gripper_streak_.Update(t, gripper_faults_, spec_.gripper_stop_after_s);
  sensors::GripperSample gs;
  gs.current = i;
  gs.width = g_.width;
  const core::Status s = grasp_.Update(i, g_.motor_velocity, &gs.grasp_force);
  assembler_.PushGripper(t, gs);
  if (spec_.log != nullptr) {  // the device's readings, as it sent them
    hal::GripperState rec = g_raw_;
    rec.stamp = t;
    spec_.log->raw.gripper.push_back(rec);
    spec_.log->grasp_force.push_back(gs.grasp_force);
  }
  return s;
}

core::Status SensingPipeline::ReadTactile(double t) {
  (void)dev_.tactile_left->Read(t, dm_.data());
  assembler_.PushTactile(0, t, dm_);
  (void)dev_.tactile_right->Read(t, dm_.data());
  assembler_.PushTactile(1, t, dm_);
  return core::Status::Ok();
}

core::Status SensingPipeline::ReadTracker(double t) {
  hal::PoseSample p;
  (void)dev_.tracker->Read(t, &p);
  if (!p.valid) return core::Status::Ok();  // lost: no pose is reported
  assembler_.PushPose(t, p.pose);
  return core::Status::Ok();
}

}  // namespace omniumi::runtime
