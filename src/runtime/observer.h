#pragma once
// The observation a policy sees at its rate, as a robot program assembles it from the runtime:
// the sensing pipeline's frame (the hub's latest sample of each modality, stale ones counted),
// the TCP in the episode's start frame from the arm's FK, the gripper's encoder width (the
// reading its monitor passed) and the width commanded. Images come from the front end (the
// twin's cameras, a robot's camera drivers). Observe does not allocate, throw or read a clock.

#include <array>

#include <Eigen/Geometry>

#include "runtime/arm_stack.h"
#include "runtime/gripper_stack.h"
#include "runtime/sensing.h"
#include "sensors/observation.h"

namespace omniumi::runtime {

struct Observation {
  double t = 0.0;                   // s since the episode started (after settling)
  sensors::ObservationFrame frame;  // wrench (TCP frame), gripper (current, F_int, width), tactile
  Eigen::Isometry3d T_start_tcp = Eigen::Isometry3d::Identity();   // TCP in the start frame (FK)
  Eigen::Isometry3d T_base_start = Eigen::Isometry3d::Identity();  // start TCP in the robot base
                                                                   // frame (the robot's own FK)
  double gripper_width = 0.0;                                      // m, motor encoder
  double gripper_command = 0.0;                                    // m, the width commanded now
  double control_hz = 10.0;  // actions per second (one per control period)
};

class Observer {
 public:
  // Not owned; each must outlive the observer. arm: a Cartesian path (its FK gives the TCP).
  Observer(const SensingPipeline* sensing, ArmStack* arm, const GripperStack* gripper)
      : sensing_(sensing), arm_(arm), gripper_(gripper) {}

  // The episode starts: the TCP's pose now is its start frame. Returns it (in the base frame).
  // std::logic_error on an arm with no Cartesian path.
  const Eigen::Isometry3d& Start();
  // The observation at clock time t (t_episode since the start), with the width commanded now.
  void Observe(double t, double t_episode, double gripper_command, Observation* obs);
  // Observations that held a stale modality (the hub's freshness check), per modality.
  [[nodiscard]] const std::array<long, sensors::kModalities>& stale_observations() const {
    return stale_;
  }

 private:
  const SensingPipeline* sensing_;
  ArmStack* arm_;
  const GripperStack* gripper_;
  Eigen::Isometry3d T_base_start_ = Eigen::Isometry3d::Identity();
  std::array<long, sensors::kModalities> stale_{};
};

}  // namespace omniumi::runtime
