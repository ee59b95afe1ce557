#pragma once
// The robot's sensing pipeline, fed by hal devices and nothing else: F/T health, tare and
// gravity compensation (the sensor's orientation from a pose source: the robot's FK or the
// tracker on hardware, the site in the twin), grasp force from the motor current, the tactile
// marker fields and the tracked pose go to the hub, which assembles the observation frames.
// sim::SensingStack builds the twin's devices and runs this; a robot program builds its drivers.
// The Read* calls do not allocate (except appending to a recording log), throw or read a clock.

#include <array>
#include <cstdint>
#include <vector>

#include "core/rotation.h"
#include "hal/devices.h"
#include "hal/replay.h"
#include "runtime/scheduler.h"
#include "sensors/grasp_force.h"
#include "sensors/gripper_monitor.h"
#include "sensors/observation.h"
#include "sensors/tactile.h"
#include "sensors/wrench.h"
#include "sensors/wrench_monitor.h"

namespace omniumi::runtime {

// Everything the devices reported, at their rates (datasets' raw/ group, hal/replay.h), and
// what the shared models made of it.
struct SensingLog {
  hal::DeviceLog raw;                     // F/T from the end of the tare on; gripper from t = 0
  std::vector<core::Vector6d> wrench_ee;  // compensated wrench per F/T reading (TCP frame)
  std::vector<double> grasp_force;        // F_int per gripper reading
  // The models' settings (the compensator's payload as tared): enough to replay the raw log.
  sensors::WrenchCompensator::Spec compensator;
  sensors::GraspForceEstimator::Spec grasp;
  sensors::GripperMonitor::Spec gripper_monitor;  // which gripper readings the estimate used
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

// The devices the pipeline reads (not owned; each must outlive it).
struct SensingDevices {
  hal::ForceTorqueSensor* ft = nullptr;  // raw readings in the sensor frame
  hal::PoseTracker* ft_pose = nullptr;   // the F/T sensor's pose in the world (orientation used)
  // Encoder, the current sensor's reading (motor_current) and the current the driver applied
  // (current_command).
  hal::Gripper* gripper = nullptr;
  hal::TactileSensor* tactile_left = nullptr;
  hal::TactileSensor* tactile_right = nullptr;
  hal::PoseTracker* tracker = nullptr;  // the device's TCP in the tracker's world; invalid: lost
};

class SensingPipeline {
 public:
  struct Spec {
    sensors::WrenchCompensator::Spec compensator;  // payload, T_sensor_ee, rate
    sensors::GraspForceEstimator::Spec grasp;
    sensors::ObservationAssembler::Spec hub;
    sensors::WrenchMonitor::Spec ft_monitor;
    sensors::GripperMonitor::Spec gripper_monitor;
    double ft_stop_after_s = 0.0;       // an unusable F/T streak this long stops the episode
    double gripper_stop_after_s = 0.0;  // the same for the gripper's encoder or current
    // > 0: re-tare the sensor's bias over the first tare_seconds, holding still, with the
    // payload's identified mass and centre of mass (what a deployment does at start-up; the
    // bias drifts between sessions). The wrench reads zero until the tare is done.
    double tare_seconds = 0.0;
    std::uint64_t seed = 0, episode = 0;  // the hub's link noise
    SensingLog* log = nullptr;            // when set, every reading is appended (recording)
  };
  struct Rates {
    double ft_hz = 0.0, gripper_hz = 0.0, tactile_hz = 0.0, tracker_hz = 0.0;
  };

  SensingPipeline(const SensingDevices& devices, const Spec& spec);

  // Registers the four reads as scheduler tasks ("sensing.ft", "sensing.gripper",
  // "sensing.tactile", "sensing.tracker") at their rates.
  void Register(Scheduler* scheduler, const Rates& rates);
  // One reading of each device at time t (what the tasks run).
  core::Status ReadFt(double t);
  core::Status ReadGripper(double t);
  core::Status ReadTactile(double t);
  core::Status ReadTracker(double t);

  // The frame at t: each status carries the hub's freshness flag (stale), the wrench's and the
  // gripper's also their monitor's faults of the last reading.
  void Assemble(double t, sensors::ObservationFrame* frame) const {
    assembler_.Assemble(t, frame);
    frame->status[sensors::kWrench].faults |= ft_faults_;
    frame->status[sensors::kGripper].faults |= gripper_faults_;
  }
  [[nodiscard]] const sensors::WrenchMonitor& ft_monitor() const { return monitor_; }
  [[nodiscard]] const std::array<long, 5>& ft_fault_counts() const { return ft_fault_counts_; }
  [[nodiscard]] const UnusableStreak& ft_streak() const { return ft_streak_; }
  [[nodiscard]] const std::array<long, sensors::kDeviceFaultBits>& gripper_fault_counts() const {
    return gripper_fault_counts_;
  }
  [[nodiscard]] const UnusableStreak& gripper_streak() const { return gripper_streak_; }
  [[nodiscard]] bool tared() const { return tare_done_; }
  [[nodiscard]] long hub_bursts() const { return assembler_.bursts(); }
  [[nodiscard]] const sensors::WrenchCompensator::Spec& compensator_spec() const {
    return compensator_.spec();
  }
  [[nodiscard]] const sensors::GraspForceEstimator::Spec& grasp_spec() const {
    return grasp_.spec();
  }

 private:
  SensingDevices dev_;
  Spec spec_;
  sensors::WrenchCompensator compensator_;
  sensors::GraspForceEstimator grasp_;
  sensors::ObservationAssembler assembler_;
  hal::WrenchSample w_;
  hal::PoseSample pose_;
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

}  // namespace omniumi::runtime
