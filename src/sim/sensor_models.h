#pragma once
// Simulated transducers with the imperfections of real ones, driven by MuJoCo's ideal signals,
// and the sensor profile (models/sensors/*.yaml) that parameterises them.
//
// F/T: w_raw = -(MuJoCo force/torque at ft_site) (the load the tool puts on the sensor: its
// weight and inertia plus every contact on the gripper) + per-device bias (drawn once from the
// seed) + random-walk drift + white noise, clamped to the range. Motor current: the driver's
// current (ideal current loop) + white noise, quantised.

#include <array>
#include <cstdint>
#include <string>

#include <mujoco/mujoco.h>

#include "core/rng.h"
#include "core/rotation.h"
#include "hal/devices.h"
#include "sensors/depth_camera.h"
#include "sensors/fisheye.h"
#include "sensors/tactile.h"

namespace omniumi::sim {

// Faults the simulated F/T device injects (profile ft.faults): events arrive as a Poisson
// process of rate_hz, each of one kind drawn from `kinds` and lasting an exponential time of mean
// duration_s; a bias jump steps the bias (random direction) and stays. Seeded from the episode.
enum FtFaultKind : std::uint32_t {
  kFtDropout = 1u << 0,     // the driver repeats its last packet (stamp and values)
  kFtNan = 1u << 1,         // one axis reads NaN or infinity
  kFtSaturation = 1u << 2,  // one axis reads its range limit
  kFtStuck = 1u << 3,       // values frozen while stamps go on
  kFtBiasJump = 1u << 4,    // the bias steps and stays
  kFtAllFaults = (1u << 5) - 1,
};
inline constexpr const char* kFtFaultNames[] = {"dropout", "nan", "saturation", "stuck",
                                                "bias_jump"};
struct FtFaultProfile {
  double rate_hz = 0.0;  // events per second; 0: none
  double duration_s = 0.05;
  std::uint32_t kinds = kFtAllFaults;
  double bias_jump_force = 80.0, bias_jump_torque = 2.0;  // N, N m
  std::uint64_t seed = 0;                                 // mixed into the episode's stream
};
// The hardware-shared monitor's thresholds (profile ft.monitor, sensors/wrench_monitor.h) and
// how long the F/T may be unusable (stale, non-finite or stuck) before the episode stops.
struct FtMonitorProfile {
  double stale_after_s = 0.005;
  int stuck_samples = 50;
  double jump_force = 50.0, jump_torque = 5.0;
  double stop_after_s = 0.1;
};
struct FtProfile {
  double rate_hz = 1000, latency = 0, noise_force = 0, noise_torque = 0, bias_force = 0,
         bias_torque = 0;
  double drift_force = 0, drift_torque = 0;
  std::array<double, 3> range_force{}, range_torque{};
  // The device's own zero offset (a fitted twin, sim/twin_params.h) instead of the one drawn
  // from the seed with bias_force / bias_torque.
  bool device_bias_set = false;
  std::array<double, 6> device_bias{};
  FtFaultProfile faults;
  FtMonitorProfile monitor;
};
struct CurrentProfile {
  double rate_hz = 1000, latency = 0, noise = 0, quantization = 0;
};
// Faults of the gripper motor (profile gripper.faults), scheduled as the F/T's: a Poisson process
// of rate_hz, each event of one kind from `kinds`, lasting an exponential time of mean duration_s.
enum GripperFaultKind : std::uint32_t {
  kGripperEncoderGlitch = 1u << 0,  // the encoder reads glitch_rad off (random sign)
  kGripperCurrentSpike = 1u << 1,   // the current sensor reads spike_A off (random sign)
  kGripperAllFaults = (1u << 2) - 1,
};
inline constexpr const char* kGripperFaultNames[] = {"encoder_glitch", "current_spike"};
struct GripperFaultProfile {
  double rate_hz = 0.0;  // events per second; 0: none
  double duration_s = 0.01;
  std::uint32_t kinds = kGripperAllFaults;
  double glitch_rad = 1.0;  // 12.5 mm of width at r_g = 12.5 mm
  double spike_A = 2.0;
  std::uint64_t seed = 0;  // mixed into the episode's stream
};
// The hardware-shared monitor's thresholds (profile gripper.monitor, sensors/gripper_monitor.h)
// and how long the encoder or the current may be unusable before the episode stops.
struct GripperMonitorProfile {
  double jump_margin_rad = 0.1, drift_rad_per_s = 1.0, spike_current_A = 0.5;
  double stop_after_s = 0.1;
};
struct GripperHealthProfile {
  GripperFaultProfile faults;
  GripperMonitorProfile monitor;
};
// The pads' gel and marker tracking (profile tactile): the gel's Young's modulus (the elastic
// marker model's stiffness) and the white noise of each tracked marker coordinate (std, m; the
// default profile's markers are noise-free).
struct TactileProfile {
  double rate_hz = 30, latency = 0;
  double youngs_modulus = 3e5, marker_noise = 0.0;
  double marker_quantization = 0.0;  // m, step of a tracked coordinate (0: continuous)
};
// Tracking loss (profile tracker.faults): Poisson events of rate_hz, each lasting an exponential
// time of mean duration_s, during which the tracker reports no pose (occlusion, SLAM lost).
struct TrackerFaultProfile {
  double rate_hz = 0.0, duration_s = 0.2;
};
struct TrackerProfile {
  double rate_hz = 100, latency = 0, noise_position = 0, noise_rotation = 0;
  TrackerFaultProfile faults;
};
struct HubProfile {
  double jitter = 0, drop_probability = 0;
  double burst_rate_hz = 0, burst_duration_s = 0.05, burst_latency_s = 0.05;  // hub.bursts
  // hub.monitor: a modality is stale once its newest sample is older than its link's latency
  // + jitter + stale_periods of its rate.
  double stale_periods = 5;
};
// Wrist fisheye RGB: the native calibration is cropped and scaled to width x height; the cube
// map's faces have face_scale x the pixel density of the image centre (cameras.h).
// Frame drops of a camera (profile fisheye.faults / depth.faults): Poisson events of rate_hz, each
// lasting an exponential time of mean duration_s, during which the camera delivers no frame (a
// USB stall, an overrun): the latest frame stays the one taken before.
struct CameraFaultProfile {
  double rate_hz = 0.0, duration_s = 0.2;
};
struct FisheyeProfile {
  double rate_hz = 30;
  CameraFaultProfile faults;
  int width = 224, height = 224;
  double face_scale = 1.0;
  sensors::KannalaBrandt native = sensors::UmiGoProFisheye();
};
struct DepthProfile {
  double rate_hz = 30;
  CameraFaultProfile faults;
  sensors::PinholeIntrinsics intrinsics;
  sensors::DepthNoiseSpec noise;
};
struct SensorProfile {
  std::string path;
  FtProfile ft;
  CurrentProfile motor_current;
  GripperHealthProfile gripper;  // optional section: no faults, the default monitor
  TactileProfile tactile;
  TrackerProfile tracker;
  HubProfile hub;
  FisheyeProfile fisheye;
  DepthProfile depth;
};

// Validated load: unknown key, missing field or negative noise -> core::UserError naming it.
SensorProfile LoadSensorProfile(const std::string& yaml_path);
std::string DefaultSensorProfilePath();  // <data dir>/models/sensors/default.yaml

class SimForceTorqueSensor final : public hal::ForceTorqueSensor {
 public:
  // seed/episode give the device's bias and the noise stream.
  SimForceTorqueSensor(const mjModel* m, const mjData* d, const FtProfile& profile,
                       std::uint64_t seed, std::uint64_t episode, const std::string& model_name);
  hal::Status Read(double t, hal::WrenchSample* sample) override;
  [[nodiscard]] const core::Vector6d& bias() const { return bias_; }
  [[nodiscard]] int site() const { return site_; }
  // Fault events injected so far, per kind (kFtFaultNames order).
  [[nodiscard]] const std::array<long, 5>& injected() const { return injected_; }

 private:
  void Inject(double t, hal::WrenchSample* sample);
  const mjData* d_;
  FtProfile p_;
  int force_adr_ = -1, torque_adr_ = -1, site_ = -1;
  core::Rng noise_, faults_;
  core::Vector6d bias_ = core::Vector6d::Zero(), drift_ = core::Vector6d::Zero();
  double t_prev_ = -1.0;
  // The fault event in progress (kind 0: none) and the next one's start.
  std::uint32_t active_ = 0;
  double next_event_t_ = 0.0, event_end_t_ = 0.0, sign_ = 1.0;
  int axis_ = 0;
  hal::WrenchSample held_;
  std::array<long, 5> injected_{};
};

// Marker field of one finger pad from MuJoCo's contacts on its gel geom: every contact force
// on the pad geom (mj_contactForce, any other geom) becomes a point load in the pad site's
// frame, and the hardware-shared elastic model gives the 126-D marker offsets.
class SimTactileSensor final : public hal::TactileSensor {
 public:
  SimTactileSensor(const mjModel* m, const mjData* d, const std::string& pad_geom,
                   const std::string& pad_site, const sensors::ElasticMarkerModel& model,
                   const std::string& model_name);
  [[nodiscard]] int markers() const override { return sensors::kMarkers; }
  // marker_offsets: 126 values [dx0, dy0, ...] in metres, pad frame.
  hal::Status Read(double t, double* marker_offsets) override;
  // The tracked markers' white noise (std, m; profile tactile.marker_noise_m), drawn from `rng`
  // in Read only when sd > 0. The rng is the caller's: both pads may share one stream.
  void SetMarkerNoise(double sd, core::Rng* rng) {
    noise_sd_ = sd;
    noise_rng_ = rng;
  }
  // The tracker's output step (m; profile tactile.marker_quantization_m; 0: continuous): each
  // marker's tracked position (rest + offset + noise) is rounded to a multiple of `step`, and the
  // offset is that minus the rounded rest position, as a tracker reports positions on its pixel
  // grid and subtracts the reference frame's.
  void SetMarkerQuantization(double step);
  // The loads of the last Read (pad frame), and the indentation per marker.
  [[nodiscard]] int loads() const { return nloads_; }
  [[nodiscard]] const sensors::PadLoad& load(int i) const { return loads_[static_cast<size_t>(i)]; }
  [[nodiscard]] const sensors::MarkerDepth& depth() const { return depth_; }
  [[nodiscard]] double normal_force() const;  // sum of pressing loads, N

 private:
  const mjModel* m_;
  const mjData* d_;
  const sensors::ElasticMarkerModel& model_;
  int geom_ = -1, site_ = -1, nloads_ = 0;
  double noise_sd_ = 0.0, quantum_ = 0.0;
  core::Rng* noise_rng_ = nullptr;
  std::array<sensors::PadLoad, 32> loads_{};
  sensors::MarkerField rest_on_grid_ = sensors::MarkerField::Zero();  // rest positions, rounded
  sensors::MarkerField dm_ = sensors::MarkerField::Zero();
  sensors::MarkerDepth depth_ = sensors::MarkerDepth::Zero();
};

// Measured motor current from the commanded one.
// The gripper motor's injected faults (profile gripper.faults), one schedule shared by every
// reader of the motor: the position loop's encoder read and the sensing stack's read of encoder
// and current see the same glitch at the same time. Advance(t) is idempotent for a given t.
class GripperFaults {
 public:
  GripperFaults(const GripperFaultProfile& p, std::uint64_t seed, std::uint64_t episode);
  [[nodiscard]] bool enabled() const { return events_.enabled() && p_.kinds != 0; }
  // Perturbs an encoder reading (angle and width; r_g: width per motor radian) or a current
  // reading taken at t.
  void Encoder(double t, double r_g, hal::GripperState* s);
  void Current(double t, double* current);
  // Events injected so far, per kind (kGripperFaultNames order).
  [[nodiscard]] const std::array<long, 2>& injected() const { return injected_; }

 private:
  // The kind of the event lasting at t (0: none).
  std::uint32_t Active(double t);
  GripperFaultProfile p_;
  core::PoissonEvents events_;
  std::uint32_t kind_ = 0;
  double sign_ = 1.0;
  std::array<long, 2> injected_{};
};

// A gripper whose encoder readings carry the motor's injected faults (GripperFaults, when set):
// the position loop's view of the motor.
class FaultyGripper final : public hal::Gripper {
 public:
  FaultyGripper(hal::Gripper* inner, double r_g) : inner_(inner), r_g_(r_g) {}
  void SetFaults(GripperFaults* faults) { faults_ = faults; }
  hal::Status Read(double t, hal::GripperState* state) override {
    const hal::Status s = inner_->Read(t, state);
    if (faults_ != nullptr) faults_->Encoder(t, r_g_, state);
    return s;
  }
  hal::Status Write(double t, const hal::GripperCommand& command) override {
    return inner_->Write(t, command);
  }

 private:
  hal::Gripper* inner_;
  double r_g_;
  GripperFaults* faults_ = nullptr;
};

class CurrentSensorModel {
 public:
  CurrentSensorModel(const CurrentProfile& p, std::uint64_t seed, std::uint64_t episode,
                     const std::string& stream)
      : p_(p), rng_(seed, episode, stream) {}
  double Measure(double current);

 private:
  CurrentProfile p_;
  core::Rng rng_;
};

}  // namespace omniumi::sim
