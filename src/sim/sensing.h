#pragma once
// The twin's sensing stack: MuJoCo -> simulated transducers (sensor_models.h) -> the
// hardware-shared processing (wrench compensation, grasp force from current, tactile marker
// fields) -> the hub -> synchronised observation frames. Each modality runs as a loop task at
// its profile rate; the policy side calls Assemble() at its own rate.

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "hal/replay.h"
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

// Everything the devices reported, at their rates (datasets' raw/ group, hal/replay.h), and
// what the shared models made of it.
struct SensingLog {
  hal::DeviceLog raw;                     // F/T from the end of the tare on; gripper from t = 0
  std::vector<core::Vector6d> wrench_ee;  // compensated wrench per F/T reading (TCP frame)
  std::vector<double> grasp_force;        // F_int per gripper reading
  // The models' settings (the compensator's payload as tared): enough to replay the raw log.
  sensors::WrenchCompensator::Spec compensator;
  sensors::GraspForceEstimator::Spec grasp;
};

// A device's unusable streak: when it began, its first fault, and whether it has lasted
// stop_after_s (the episode then stops safely; a stop is final, the streak no longer moves).
struct UnusableStreak {
  double since = -1.0;
  bool stop = false;
  const char* fault = "";
  // One reading at t with its unusable fault bits (0: usable).
  void Update(double t, std::uint32_t unusable, double stop_after_s) {
    if (unusable == 0) {
      if (!stop) since = -1.0;
      return;
    }
    if (since < 0.0) {
      since = t;
      fault = sensors::DeviceFaultName(unusable);
    }
    if (t - since + 1e-9 >= stop_after_s) stop = true;
  }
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
  };
  // Wires the tasks into `loop`; names are resolved now (core::UserError if missing).
  SensingStack(const mjModel* m, mjData* d, Loop* loop, const Spec& spec,
               const std::string& model_name);

  // The frame at t: each status carries the hub's freshness flag (stale), the wrench's and the
  // gripper's also their monitor's faults of the last reading.
  void Assemble(double t, sensors::ObservationFrame* frame) const {
    assembler_.Assemble(t, frame);
    frame->status[sensors::kWrench].faults |= ft_faults_;
    frame->status[sensors::kGripper].faults |= gripper_faults_;
  }
  // F/T health (sensors::WrenchMonitor): readings flagged per fault bit, and whether the F/T has
  // been unusable (stale, non-finite or stuck) for the profile's ft.monitor.stop_after_s, with
  // the fault and when that began: the episode then stops safely.
  [[nodiscard]] const sensors::WrenchMonitor& ft_monitor() const { return monitor_; }
  [[nodiscard]] const std::array<long, 5>& ft_fault_counts() const { return ft_fault_counts_; }
  [[nodiscard]] const UnusableStreak& ft_streak() const { return ft_streak_; }
  [[nodiscard]] bool ft_unusable() const { return ft_streak_.stop; }
  // Gripper health (sensors::GripperMonitor on the encoder and the current): readings flagged
  // per fault bit, and whether encoder or current has been unusable for the profile's
  // gripper.monitor.stop_after_s, with the fault and when that began.
  [[nodiscard]] const std::array<long, sensors::kDeviceFaultBits>& gripper_fault_counts() const {
    return gripper_fault_counts_;
  }
  [[nodiscard]] const UnusableStreak& gripper_streak() const { return gripper_streak_; }
  [[nodiscard]] bool gripper_unusable() const { return gripper_streak_.stop; }
  // For reports and tests.
  [[nodiscard]] const SimForceTorqueSensor& ft() const { return *ft_; }
  [[nodiscard]] const SimTactileSensor& tactile(int pad) const {
    return pad == 0 ? *tac_l_ : *tac_r_;
  }
  [[nodiscard]] bool tared() const { return tare_done_; }
  // Injected tracking losses and hub latency bursts so far.
  [[nodiscard]] long tracker_losses() const { return tracker_losses_.events(); }
  [[nodiscard]] long hub_bursts() const { return assembler_.bursts(); }
  [[nodiscard]] const Eigen::Isometry3d& T_sensor_tcp() const { return T_sensor_tcp_; }
  [[nodiscard]] const sensors::WrenchCompensator::Spec& compensator_spec() const {
    return compensator_->spec();
  }
  [[nodiscard]] const sensors::GraspForceEstimator::Spec& grasp_spec() const {
    return grasp_.spec();
  }
  [[nodiscard]] const sensors::PayloadParams& payload() const {
    return compensator_->spec().payload;
  }

 private:
  Spec spec_;
  const mjData* d_;
  std::unique_ptr<SimForceTorqueSensor> ft_;
  std::unique_ptr<MujocoGripper> gripper_;
  std::unique_ptr<CurrentSensorModel> current_;
  sensors::ElasticMarkerModel gel_;
  std::unique_ptr<SimTactileSensor> tac_l_, tac_r_;
  std::unique_ptr<sensors::WrenchCompensator> compensator_;
  sensors::GraspForceEstimator grasp_;
  sensors::ObservationAssembler assembler_;
  core::Rng tracker_noise_;
  core::Rng marker_noise_;  // profile tactile.marker_noise_m (drawn only when > 0)
  core::PoissonEvents tracker_losses_;
  int tcp_site_ = -1;
  Eigen::Isometry3d T_sensor_tcp_ = Eigen::Isometry3d::Identity();
  hal::WrenchSample w_;
  sensors::WrenchMonitor monitor_;
  std::uint32_t ft_faults_ = 0;
  std::array<long, 5> ft_fault_counts_{};  // per bit of sensors::DeviceFault
  UnusableStreak ft_streak_;
  core::Vector6d tare_sum_ = core::Vector6d::Zero();
  long tare_n_ = 0;
  bool tare_done_ = true;
  hal::GripperState g_, g_raw_;
  sensors::GripperMonitor gripper_monitor_;
  std::uint32_t gripper_faults_ = 0;
  std::array<long, sensors::kDeviceFaultBits> gripper_fault_counts_{};
  UnusableStreak gripper_streak_;
  sensors::MarkerField dm_ = sensors::MarkerField::Zero();
};

sensors::ObservationAssembler::Spec HubSpecFromProfile(const SensorProfile& p);
sensors::GripperMonitor::Spec GripperMonitorSpec(const GripperMonitorProfile& p,
                                                 double width_per_rad);

}  // namespace omniumi::sim
