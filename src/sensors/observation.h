#pragma once
// Synchronised observation frames: each modality arrives at its own rate and latency; the frame
// handed to a policy at its rate holds the latest sample of each with its timestamp and age, as
// on hardware, and reports missing and dropped samples instead of failing.

#include <array>
#include <cstdint>

#include <Eigen/Geometry>

#include "core/rotation.h"
#include "sensors/hub.h"
#include "sensors/tactile.h"
#include "sensors/wrench_monitor.h"

namespace omniumi::sensors {

enum Modality : int {
  kWrench = 0,
  kGripper,
  kTactileLeft,
  kTactileRight,
  kTrajectory,
  kModalities
};
const char* ModalityName(int modality);

struct GripperSample {
  double current = 0.0;      // A, measured
  double grasp_force = 0.0;  // N, F_int estimate
  double width = 0.0;        // m
};

struct ModalityStatus {
  bool valid = false;  // at least one sample has arrived
  double stamp = 0.0;  // s, when the sample was taken
  double age = 0.0;    // s, frame time - stamp
  std::uint64_t received = 0, dropped = 0;
  // The device monitor's fault bits of the latest reading (sensors::DeviceFault; the F/T's
  // WrenchMonitor and the gripper's GripperMonitor); DeviceFaultName() gives the reason.
  std::uint32_t faults = 0;
};

// The freshness check, shared with the hardware: kFaultStale when a stream checked against
// max_age_s (> 0) has no sample yet or its newest one, taken at `stamp`, is older than that at t.
inline std::uint32_t Freshness(double t, bool valid, double stamp, double max_age_s) {
  return max_age_s > 0.0 && (!valid || t - stamp > max_age_s) ? kFaultStale : kFaultNone;
}

struct ObservationFrame {
  double t = 0.0;
  core::Vector6d wrench = core::Vector6d::Zero();  // compensated external wrench, EE frame
  GripperSample gripper;
  MarkerField tactile_left = MarkerField::Zero(), tactile_right = MarkerField::Zero();
  Eigen::Isometry3d tcp_relative = Eigen::Isometry3d::Identity();  // pose w.r.t. episode start
  std::array<ModalityStatus, kModalities> status{};
};

class ObservationAssembler {
 public:
  struct Spec {
    std::array<HubLinkSpec, kModalities> links{};
    HubBurstSpec bursts;  // the simulated hub's latency bursts (none by default)
    // Freshness check, shared with the hardware: a modality whose newest sample is older than
    // this (or that has none) is flagged kFaultStale in its status; 0: not checked.
    std::array<double, kModalities> max_age_s{};
  };
  ObservationAssembler(const Spec& spec, std::uint64_t seed, std::uint64_t episode);

  // Device side (each at its own rate): the sample and when it was taken.
  void PushWrench(double t, const core::Vector6d& w) { wrench_.Push(t, w, bursts_.Delay(t)); }
  void PushGripper(double t, const GripperSample& g) { gripper_.Push(t, g, bursts_.Delay(t)); }
  void PushTactile(int pad, double t, const MarkerField& dm) {
    (pad == 0 ? tactile_l_ : tactile_r_).Push(t, dm, bursts_.Delay(t));
  }
  // Tracker pose in its world frame; the first pose pushed defines the episode start (UMI style).
  void PushPose(double t, const Eigen::Isometry3d& T_world_tcp);

  // Policy side: the latest of everything that has arrived by t, each status's faults set to
  // kFaultStale or none by the freshness check. Allocation-free.
  void Assemble(double t, ObservationFrame* frame) const;
  [[nodiscard]] long bursts() const { return bursts_.bursts(); }

 private:
  HubLink<core::Vector6d> wrench_;
  HubLink<GripperSample> gripper_;
  HubLink<MarkerField, 8> tactile_l_, tactile_r_;
  HubLink<Eigen::Isometry3d, 16> pose_;
  HubBursts bursts_;
  std::array<double, kModalities> max_age_s_{};
  Eigen::Isometry3d start_inv_ = Eigen::Isometry3d::Identity();
  bool has_start_ = false;
};

}  // namespace omniumi::sensors
