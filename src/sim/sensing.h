#pragma once
// The twin's sensing stack: MuJoCo -> simulated transducers (sensor_models.h), as hal devices ->
// the robot's own sensing pipeline (runtime::SensingPipeline: wrench compensation, grasp force
// from current, tactile marker fields, the hub, synchronised observation frames). Each modality
// runs as a loop task at its profile rate; the policy side calls Assemble() at its own rate.

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "hal/replay.h"
#include "runtime/sensing.h"
#include "sensors/grasp_force.h"
#include "sensors/gripper_monitor.h"
#include "sensors/observation.h"
#include "sensors/tactile.h"
#include "sensors/wrench.h"
#include "sensors/wrench_monitor.h"
#include "sim/loop.h"
#include "sim/mujoco_hal.h"
#include "sim/scene_config.h"
#include "sim/sensor_models.h"

namespace omniumi::sim {

using SensingLog = runtime::SensingLog;
using UnusableStreak = runtime::UnusableStreak;

// The gripper motor as the sensing side sees it: the encoder, the current sensor's model of the
// current the driver applied (the last ctrl written), and the motor's injected faults.
class SimGripperSensing final : public hal::Gripper {
 public:
  // k_tau: the motor's true torque constant (ctrl / k_tau is the applied current).
  SimGripperSensing(const mjModel* m, mjData* d, const GripperParams& gripper, double k_tau,
                    const CurrentProfile& current, std::uint64_t seed, std::uint64_t episode,
                    GripperFaults* faults, const std::string& model_name);
  hal::Status Read(double t, hal::GripperState* state) override;
  hal::Status Write(double, const hal::GripperCommand&) override { return hal::Status::Ok(); }

 private:
  const mjData* d_;
  MujocoGripper encoder_;
  CurrentSensorModel current_;
  GripperFaults* faults_;
  double k_tau_ = 0.0, r_g_ = 0.0;
  int actuator_ = -1;
};

// The tracker: a site's pose with the profile's white noise and its tracking losses (a lost
// tracker reports no valid pose).
class SimTracker final : public hal::PoseTracker {
 public:
  SimTracker(const mjModel* m, const mjData* d, const std::string& site,
             const TrackerProfile& profile, std::uint64_t seed, std::uint64_t episode,
             const std::string& model_name);
  hal::Status Read(double t, hal::PoseSample* sample) override;
  [[nodiscard]] long losses() const { return losses_.events(); }

 private:
  const mjData* d_;
  int site_ = -1;
  TrackerProfile p_;
  core::Rng noise_;
  core::PoissonEvents losses_;
};

class SensingStack {
 public:
  struct Spec {
    SensorProfile profile;
    GripperParams gripper;
    sensors::PayloadParams payload;  // from payload identification (calibrate-ft)
    std::string tcp_site = "tcp";
    std::uint64_t seed = 0, episode = 0;
    // > 0: re-tare the sensor's bias over the first tare_seconds, holding still, with the
    // payload's identified mass and centre of mass (what a deployment does at start-up; the
    // bias drifts between sessions). The wrench reads zero until the tare is done.
    double tare_seconds = 0.0;
    SensingLog* log = nullptr;  // when set, every reading is appended (recording)
    // The gripper motor's injected faults, shared with the position loop's read (not owned).
    GripperFaults* gripper_faults = nullptr;
    // The motor's true torque constant (a fitted device's, Twin::motor_k_tau()); 0: the
    // driver's, gripper.k_tau. The current sensor reads the applied torque over it.
    double motor_k_tau = 0.0;
    // The F/T sensor's orientation for the compensation (not owned): on an arm, the FK of the
    // joint readings (runtime::ArmStack::ft_pose()); null: the F/T site's pose, as the handheld
    // device's tracker reports it.
    hal::PoseTracker* ft_pose = nullptr;
  };
  // Wires the tasks into `loop`; names are resolved now (core::UserError if missing).
  SensingStack(const mjModel* m, mjData* d, Loop* loop, const Spec& spec,
               const std::string& model_name);

  // The frame at t: each status carries the hub's freshness flag (stale), the wrench's and the
  // gripper's also their monitor's faults of the last reading.
  void Assemble(double t, sensors::ObservationFrame* frame) const { pipeline_->Assemble(t, frame); }
  // F/T health (sensors::WrenchMonitor): readings flagged per fault bit, and whether the F/T has
  // been unusable (stale, non-finite or stuck) for the profile's ft.monitor.stop_after_s, with
  // the fault and when that began: the episode then stops safely.
  [[nodiscard]] const sensors::WrenchMonitor& ft_monitor() const { return pipeline_->ft_monitor(); }
  [[nodiscard]] const std::array<long, 5>& ft_fault_counts() const {
    return pipeline_->ft_fault_counts();
  }
  [[nodiscard]] const UnusableStreak& ft_streak() const { return pipeline_->ft_streak(); }
  [[nodiscard]] bool ft_unusable() const { return ft_streak().stop; }
  // Gripper health (sensors::GripperMonitor on the encoder and the current): readings flagged
  // per fault bit, and whether encoder or current has been unusable for the profile's
  // gripper.monitor.stop_after_s, with the fault and when that began.
  [[nodiscard]] const std::array<long, sensors::kDeviceFaultBits>& gripper_fault_counts() const {
    return pipeline_->gripper_fault_counts();
  }
  [[nodiscard]] const UnusableStreak& gripper_streak() const { return pipeline_->gripper_streak(); }
  [[nodiscard]] bool gripper_unusable() const { return gripper_streak().stop; }
  // The robot's pipeline these transducers feed (what the observer reads).
  [[nodiscard]] const runtime::SensingPipeline& pipeline() const { return *pipeline_; }
  // For reports and tests.
  [[nodiscard]] const SimForceTorqueSensor& ft() const { return *ft_; }
  [[nodiscard]] const SimTactileSensor& tactile(int pad) const {
    return pad == 0 ? *tac_l_ : *tac_r_;
  }
  [[nodiscard]] bool tared() const { return pipeline_->tared(); }
  // Injected tracking losses and hub latency bursts so far.
  [[nodiscard]] long tracker_losses() const { return tracker_->losses(); }
  [[nodiscard]] long hub_bursts() const { return pipeline_->hub_bursts(); }
  [[nodiscard]] const Eigen::Isometry3d& T_sensor_tcp() const { return T_sensor_tcp_; }
  [[nodiscard]] const sensors::WrenchCompensator::Spec& compensator_spec() const {
    return pipeline_->compensator_spec();
  }
  [[nodiscard]] const sensors::GraspForceEstimator::Spec& grasp_spec() const {
    return pipeline_->grasp_spec();
  }
  [[nodiscard]] const sensors::PayloadParams& payload() const {
    return pipeline_->compensator_spec().payload;
  }

 private:
  std::unique_ptr<SimForceTorqueSensor> ft_;
  std::unique_ptr<MujocoSiteTracker> site_pose_;  // the F/T site, without spec.ft_pose
  std::unique_ptr<SimGripperSensing> gripper_;
  sensors::ElasticMarkerModel gel_;
  core::Rng marker_noise_;  // profile tactile.marker_noise_m (drawn only when > 0)
  std::unique_ptr<SimTactileSensor> tac_l_, tac_r_;
  std::unique_ptr<SimTracker> tracker_;
  Eigen::Isometry3d T_sensor_tcp_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<runtime::SensingPipeline> pipeline_;
};

sensors::ObservationAssembler::Spec HubSpecFromProfile(const SensorProfile& p);
sensors::GripperMonitor::Spec GripperMonitorSpec(const GripperMonitorProfile& p,
                                                 double width_per_rad);

}  // namespace omniumi::sim
