#pragma once
// Datasets from the twin (docs/datasets.md): `omniumi record` writes robomimic's HDF5 layout,
//   data/                attrs env_args (JSON), total, omniumi_spec_version
//   data/demo_<i>/       attrs num_samples, seed, success, outcome, reason
//     obs/<key>          [T, ...] the spec's keys (docs/policy_spec.md), one per control period
//     actions [T, 13], rewards [T], dones [T] (int64)
//     context/<key>      the episode's calibration (T_base_start, T_tcp_depth, ...)
//     raw/               every device reading at its own rate (the replay backend's input):
//                        ft_stamp [N], ft [N, 6], ft_pose [N, 4, 4], ft_wrench_ee [N, 6],
//                        gripper_stamp [M], motor_current, motor_velocity, gripper_width,
//                        grasp_force [M]; attrs: the compensator's and estimator's settings
// and the replay of a raw/ group through the shared sensor models.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <vector>

#include "hal/replay.h"
#include "sensors/grasp_force.h"
#include "sensors/gripper_monitor.h"
#include "sensors/wrench.h"
#include "sim/gl_context.h"
#include "tasks/task.h"

namespace omniumi::data {

struct RecordRequest {
  std::string task, policy, out;
  std::vector<std::string> params;  // key=value (task first, else policy)
  std::uint64_t seed = 0;           // episode i gets seed + i
  int episodes = 1;
  bool rgb = true, depth = true;  // image observations (rendered for the dataset)
  sim::GlBackend gl = sim::GlBackend::kOsmesa;
  // Depth stored as the valid-pixel mean of f x f blocks (the resolution a model reads; the
  // attribute data.depth_downsample says f).
  int depth_downsample = 1;
  tasks::ActionNoiseConfig noise;     // DART: executed = command + noise; the label is the command
  const sim::Gains* gains = nullptr;  // --gains FILE (controller gains, a fitted device's twin:)
  std::string gains_file;             // recorded in env_kwargs
};

struct RecordSummary {
  int episodes = 0, successes = 0;
  std::int64_t samples = 0;
  std::uintmax_t bytes = 0;
};

// Runs the episodes and writes the file (a temporary beside it, renamed at the end: an
// interrupted run leaves no half-written dataset). `progress` after each episode.
RecordSummary Record(
    const RecordRequest& r,
    const std::function<void(int, const tasks::EpisodeResult&, std::int64_t)>& progress = {});

// A demo's raw/ group and the settings to replay it.
struct ReplayLog {
  hal::DeviceLog log;
  std::vector<core::Vector6d> wrench_ee;  // as recorded (online)
  std::vector<double> grasp_force;
  sensors::WrenchCompensator::Spec compensator;
  sensors::GraspForceEstimator::Spec grasp;
  // The gripper monitor the online estimate ran (absent in logs recorded before it was kept).
  std::optional<sensors::GripperMonitor::Spec> gripper_monitor;
};
// core::UserError naming the file and what is missing.
ReplayLog LoadReplayLog(const std::string& path, int demo);

struct ReplayResult {
  std::vector<double> ft_stamp, gripper_stamp;
  std::vector<core::Vector6d> wrench_ee;  // recomputed
  std::vector<double> grasp_force;
  double max_wrench_diff = 0.0, max_grasp_diff = 0.0;  // vs the recorded outputs
};
// Plays the log through hal's replay drivers into WrenchCompensator and, through the robot's
// gripper read (runtime::SensingPipeline: the monitor, then GraspForceEstimator), the grasp force.
ReplayResult Replay(const ReplayLog& log);

}  // namespace omniumi::data
