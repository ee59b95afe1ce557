#pragma once
// Excitation protocols for fitting the twin to a device (`omniumi protocol`, `omniumi
// calibrate`): scripts a lab runs on the device and the twin runs on scenes/calib_bench, so that
// logs of the same protocol compare sample for sample.
//
//   gripper_free   the gripper in free air: width steps, a 0.5-5 Hz chirp, then a slow close
//                  and open (7 s). Excites the slide's inertia and viscous friction (fast) and
//                  its Coulomb friction (slow) against the motor torque.
//   gripper_block  squeezes of the instrumented reference block at four depths, then a slip:
//                  the block is pulled 8 mm along the approach axis while held (6 s). The
//                  block's load cell gives the squeeze (k_tau against the current) and the shear
//                  in slip (the pads' friction); the width under load, the pads' softness.
//   pad_press      the gel pads pressed onto the reference block's flat faces: six presses at
//                  spots drawn along the pads' approach axis and depths drawn from the seed, no
//                  slip (5.7 s). Its logged marker fields (30 Hz) against the replay give the
//                  gel's stiffness, the unloaded frames between presses the markers' noise. (Only
//                  this protocol logs tactile frames: in gripper_block's slip the marker field
//                  hinges on where the pads micro-slip, which a twin a few % off does not repeat.)
//   ft_static      eight static orientations of the device, 0.6 s to settle then 1 s recorded
//                  each (12.8 s): the F/T zero offset, noise and drift.
//
// Every script is drawn from its seed (the step widths, squeeze depths and orientations), so
// repeats differ; the log carries the script itself, not the seed, so a hardware log replays the
// same way.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/rotation.h"
#include "sensors/tactile.h"
#include "sim/model.h"
#include "sim/twin_params.h"

namespace omniumi::calib {

const std::vector<std::string>& ProtocolNames();
// core::UserError naming the choices for an unknown name.
void CheckProtocol(const std::string& name, const std::string& where);

// The inputs of one run, one entry per 1 kHz sample.
struct Script {
  std::string protocol;
  std::vector<double> width_command;     // m, the gripper's width target
  std::vector<double> block_z;           // m, the block's offset along world z from the grasp pose
  std::vector<int> block_in;             // 1: the block is between the pads, 0: parked aside
  std::vector<Eigen::Quaterniond> hand;  // the hand's orientation in the world
  std::vector<int> recorded;             // 1: a sample the fit compares (ft_static: settled)
  [[nodiscard]] std::size_t size() const { return width_command.size(); }
};
Script MakeScript(const std::string& protocol, std::uint64_t seed);

// What the device's sensors read, one entry per sample (after each 1 kHz step).
struct Streams {
  std::vector<double> t;
  std::vector<double> gripper_width;       // m, encoder
  std::vector<double> motor_velocity;      // rad/s
  std::vector<double> motor_current;       // A, as measured
  std::vector<double> current_command;     // A, the driver's command
  std::vector<double> block_force;         // N, the load cell's squeeze (mean of the two pads)
  std::vector<double> block_shear;         // N, the load cell's force along world z
  std::vector<core::Vector6d> ft;          // raw F/T reading, sensor frame
  std::vector<Eigen::Isometry3d> ft_pose;  // sensor pose in the world
  // Tactile frames at the profile's rate (pad_press): the time of each and both pads' marker
  // offsets, left then right (2 x 126 values a frame, m, pad frames).
  std::vector<double> tactile_t;
  std::vector<double> tactile_markers;  // tactile_t.size() x kTactileFrame
};
inline constexpr int kTactileFrame = 2 * sensors::kMarkerDims;
// Whether a protocol's logs carry tactile frames.
bool HasTactile(const std::string& protocol);

// The bench's physics step (s): also the sample period of every stream.
inline constexpr double kBenchTimestep = 0.001;

// The reference block's width along the closing axis (m, scenes/calib_bench.xml).
inline constexpr double kBlockWidth = 0.040;

// The load cell's noise (std, N): a reference instrument, known, not fitted.
inline constexpr double kLoadCellNoiseN = 0.02;

// A drawn device's marker noise (std, m) before the +-range factor: the nominal twin's markers
// are noise-free, a device's are not (sub-pixel centroid tracking, ~1/10 px at ~50 um/px).
inline constexpr double kDeviceMarkerNoiseM = 5e-6;

struct SimOptions {
  bool noise = false;             // sensor noise, bias and drift (a device); off: the ideal twin
  std::uint64_t device_seed = 0;  // the noise streams and, unless twin sets it, the F/T bias
  sim::ModelCache* models = nullptr;  // the compiled bench, parsed once (thread-safe)
};

// Runs the script on scenes/calib_bench with the parameters `params` (absent: the model files'
// and the default sensor profile's). Deterministic in (script, params, options).
Streams Simulate(const Script& script, const sim::TwinParams& params, const SimOptions& options);

// A simulated device drawn around the nominal twin (seeded): every parameter of TwinParamList()
// times U(1 - range, 1 + range), the F/T zero offset from the profile's device-to-device spread,
// the pads' time constant no stiffer than MuJoCo allows (2 steps), the marker noise around
// kDeviceMarkerNoiseM.
sim::TwinParams RandomDevice(std::uint64_t seed, double range);

// The twin's nominal parameters (every TwinParamList() entry) on the calibration bench.
std::map<std::string, double> BenchNominal();

}  // namespace omniumi::calib
