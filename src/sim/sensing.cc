#include "sim/sensing.h"

#include "core/rotation.h"
#include "sim/model.h"

namespace omniumi::sim {

namespace {

sensors::WrenchMonitor::Spec MonitorSpec(const FtProfile& p) {
  sensors::WrenchMonitor::Spec s;
  for (int i = 0; i < 3; ++i) {
    s.range[i] = p.range_force[static_cast<std::size_t>(i)];
    s.range[3 + i] = p.range_torque[static_cast<std::size_t>(i)];
  }
  s.stale_after_s = p.monitor.stale_after_s;
  s.stuck_samples = p.monitor.stuck_samples;
  s.jump_force = p.monitor.jump_force;
  s.jump_torque = p.monitor.jump_torque;
  return s;
}

}  // namespace

sensors::GripperMonitor::Spec GripperMonitorSpec(const GripperMonitorProfile& p,
                                                 double width_per_rad) {
  sensors::GripperMonitor::Spec s;
  s.width_per_rad = width_per_rad;
  s.jump_margin_rad = p.jump_margin_rad;
  s.drift_rad_per_s = p.drift_rad_per_s;
  s.spike_current_A = p.spike_current_A;
  return s;
}

sensors::ObservationAssembler::Spec HubSpecFromProfile(const SensorProfile& p) {
  sensors::ObservationAssembler::Spec s;
  auto link = [&](double latency) {
    return sensors::HubLinkSpec{latency, p.hub.jitter, p.hub.drop_probability};
  };
  s.links[sensors::kWrench] = link(p.ft.latency);
  s.links[sensors::kGripper] = link(p.motor_current.latency);
  s.links[sensors::kTactileLeft] = link(p.tactile.latency);
  s.links[sensors::kTactileRight] = link(p.tactile.latency);
  s.links[sensors::kTrajectory] = link(p.tracker.latency);
  s.bursts = {p.hub.burst_rate_hz, p.hub.burst_duration_s, p.hub.burst_latency_s};
  const auto max_age = [&](double latency, double rate_hz) {
    return latency + p.hub.jitter + p.hub.stale_periods / rate_hz;
  };
  s.max_age_s[sensors::kWrench] = max_age(p.ft.latency, p.ft.rate_hz);
  s.max_age_s[sensors::kGripper] = max_age(p.motor_current.latency, p.motor_current.rate_hz);
  s.max_age_s[sensors::kTactileLeft] = max_age(p.tactile.latency, p.tactile.rate_hz);
  s.max_age_s[sensors::kTactileRight] = max_age(p.tactile.latency, p.tactile.rate_hz);
  s.max_age_s[sensors::kTrajectory] = max_age(p.tracker.latency, p.tracker.rate_hz);
  return s;
}

SensingStack::SensingStack(const mjModel* m, mjData* d, Loop* loop, const Spec& spec,
                           const std::string& model_name)
    : spec_(spec),
      d_(d),
      gel_(
          sensors::ElasticMarkerModel::Spec{.youngs_modulus = spec.profile.tactile.youngs_modulus}),
      grasp_({.k_tau = spec.gripper.k_tau,
              .r_g = spec.gripper.r_g,
              .rate_hz = spec.profile.motor_current.rate_hz}),
      assembler_(HubSpecFromProfile(spec.profile), spec.seed, spec.episode),
      tracker_noise_(spec.seed, spec.episode, "tracker_noise"),
      marker_noise_(spec.seed, spec.episode, "tactile_marker_noise"),
      tracker_losses_(spec.profile.tracker.faults.rate_hz, spec.profile.tracker.faults.duration_s,
                      core::Rng(spec.seed, spec.episode, "tracker_faults")),
      monitor_(MonitorSpec(spec.profile.ft)),
      gripper_monitor_(GripperMonitorSpec(spec.profile.gripper.monitor, spec.gripper.r_g)) {
  const SensorProfile& p = spec.profile;
  ft_ = std::make_unique<SimForceTorqueSensor>(m, d, p.ft, spec.seed, spec.episode, model_name);
  gripper_ = std::make_unique<MujocoGripper>(
      m, d,
      MujocoGripper::Spec{"gripper_travel", true, "gripper_motor", spec.gripper.k_tau,
                          spec.gripper.r_g, spec.gripper.width_open, spec.gripper.r_g},
      model_name);
  current_ = std::make_unique<CurrentSensorModel>(p.motor_current, spec.seed, spec.episode,
                                                  "gripper_current");
  tac_l_ = std::make_unique<SimTactileSensor>(m, d, "pad_left_geom", "pad_left", gel_, model_name);
  tac_r_ =
      std::make_unique<SimTactileSensor>(m, d, "pad_right_geom", "pad_right", gel_, model_name);
  tac_l_->SetMarkerNoise(p.tactile.marker_noise, &marker_noise_);
  tac_r_->SetMarkerNoise(p.tactile.marker_noise, &marker_noise_);
  tcp_site_ = RequireId(m, mjOBJ_SITE, spec.tcp_site, model_name);
  // The TCP in the sensor frame, from the model's mount (constant: both are on the tool side).
  mj_kinematics(m, d);
  T_sensor_tcp_ = SitePose(d, ft_->site()).inverse() * SitePose(d, tcp_site_);
  sensors::WrenchCompensator::Spec cs;
  cs.payload = spec.payload;
  cs.T_sensor_ee = T_sensor_tcp_;
  cs.rate_hz = p.ft.rate_hz;
  compensator_ = std::make_unique<sensors::WrenchCompensator>(cs);

  tare_done_ = spec.tare_seconds <= 0.0;
  if (spec_.log != nullptr) {
    spec_.log->compensator = compensator_->spec();
    spec_.log->grasp = grasp_.spec();
  }
  loop->Add("sensing.ft", Stage::kRead, p.ft.rate_hz, [this](double t, double) {
    (void)ft_->Read(t, &w_);
    // Health first: a reading that is stale, non-finite or stuck is not used (the wrench holds
    // its last value and its age grows); a saturated one or a jump is used and flagged. These
    // are device faults, counted apart from the controllers' (the status stays OK).
    (void)monitor_.Check(t, w_.stamp, w_.w, &ft_faults_);
    for (std::size_t b = 0; b < ft_fault_counts_.size(); ++b)
      if (ft_faults_ & (1u << b)) ++ft_fault_counts_[b];
    constexpr std::uint32_t kUnusable =
        sensors::kFaultStale | sensors::kFaultNonFinite | sensors::kFaultStuck;
    ft_streak_.Update(t, ft_faults_ & kUnusable, spec_.profile.ft.monitor.stop_after_s);
    if (ft_faults_ & kUnusable) return core::Status::Ok();
    // The sensor's orientation: on hardware from the tracker or the robot's FK; here the site.
    const Eigen::Matrix3d R = SitePose(d_, ft_->site()).linear();
    if (!tare_done_) {
      sensors::PayloadParams unbiased = compensator_->spec().payload;
      unbiased.force_bias.setZero();
      unbiased.torque_bias.setZero();
      tare_sum_ += w_.w - sensors::PayloadWrench(unbiased, R, compensator_->spec().g_world);
      ++tare_n_;
      if (t + 1e-9 >= spec_.tare_seconds) {
        const core::Vector6d bias = tare_sum_ / static_cast<double>(tare_n_);
        unbiased.force_bias = bias.head<3>();
        unbiased.torque_bias = bias.tail<3>();
        compensator_->SetPayload(unbiased);
        if (spec_.log != nullptr) spec_.log->compensator = compensator_->spec();
        tare_done_ = true;
      }
      assembler_.PushWrench(t, core::Vector6d::Zero());
      return core::Status::Ok();
    }
    core::Vector6d w_ee;
    const core::Status s = compensator_->Update(R, w_.w, &w_ee);
    assembler_.PushWrench(t, w_ee);
    if (spec_.log != nullptr) {
      hal::WrenchSample raw = w_;
      raw.stamp = t;
      hal::PoseSample pose;
      pose.stamp = t;
      pose.pose = SitePose(d_, ft_->site());
      pose.valid = true;
      spec_.log->raw.ft.push_back(raw);
      spec_.log->raw.ft_pose.push_back(pose);
      spec_.log->wrench_ee.push_back(w_ee);
    }
    return s;
  });
  // The gripper's current sensor reads what the driver applies (the last ctrl written).
  const int act = RequireId(m, mjOBJ_ACTUATOR, "gripper_motor", model_name);
  loop->Add(
      "sensing.gripper", Stage::kRead, p.motor_current.rate_hz, [this, act](double t, double) {
        (void)gripper_->Read(t, &g_raw_);
        const double k = spec_.motor_k_tau > 0.0 ? spec_.motor_k_tau : spec_.gripper.k_tau;
        const double commanded = d_->ctrl[act] / k;
        double measured = current_->Measure(commanded);
        if (GripperFaults* f = spec_.gripper_faults; f != nullptr) {
          f->Encoder(t, spec_.gripper.r_g, &g_raw_);
          f->Current(t, &measured);
        }
        // Health first: an encoder reading or a current the monitor does not pass is not
        // used (the last good one holds); these are device faults, counted apart from
        // the controllers' (the status stays OK).
        double i = 0.0;
        gripper_faults_ = gripper_monitor_.CheckEncoder(g_raw_, &g_) |
                          gripper_monitor_.CheckCurrent(measured, commanded, &i);
        for (std::size_t b = 0; b < gripper_fault_counts_.size(); ++b)
          if (gripper_faults_ & (1u << b)) ++gripper_fault_counts_[b];
        gripper_streak_.Update(t, gripper_faults_, spec_.profile.gripper.monitor.stop_after_s);
        sensors::GripperSample gs;
        gs.current = i;
        gs.width = g_.width;
        const core::Status s = grasp_.Update(i, g_.motor_velocity, &gs.grasp_force);
        assembler_.PushGripper(t, gs);
        if (spec_.log != nullptr) {  // the device's readings, as it sent them
          hal::GripperState rec = g_raw_;
          rec.stamp = t;
          rec.motor_current = measured;
          spec_.log->raw.gripper.push_back(rec);
          spec_.log->grasp_force.push_back(gs.grasp_force);
        }
        return s;
      });
  loop->Add("sensing.tactile", Stage::kRead, p.tactile.rate_hz, [this](double t, double) {
    (void)tac_l_->Read(t, dm_.data());
    assembler_.PushTactile(0, t, dm_);
    (void)tac_r_->Read(t, dm_.data());
    assembler_.PushTactile(1, t, dm_);
    return core::Status::Ok();
  });
  loop->Add("sensing.tracker", Stage::kRead, p.tracker.rate_hz, [this](double t, double) {
    if (tracker_losses_.Active(t)) return core::Status::Ok();  // lost: no pose is reported
    Eigen::Isometry3d T = SitePose(d_, tcp_site_);
    const TrackerProfile& tp = spec_.profile.tracker;
    for (int i = 0; i < 3; ++i) T.translation()[i] += tracker_noise_.Normal(0.0, tp.noise_position);
    const Eigen::Vector3d w(tracker_noise_.Normal(0.0, tp.noise_rotation),
                            tracker_noise_.Normal(0.0, tp.noise_rotation),
                            tracker_noise_.Normal(0.0, tp.noise_rotation));
    T.linear() = core::ExpSO3(w) * T.linear();
    assembler_.PushPose(t, T);
    return core::Status::Ok();
  });
}

}  // namespace omniumi::sim
