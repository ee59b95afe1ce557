#pragma once
// The paper's Sec. 4.1 gravity-compensation experiment in the twin: the arm moves the gripper
// through N distinct static orientations, records the raw F/T stream at each, identifies the
// payload with the hardware-shared least squares, and compares raw and compensated forces.
// Orientation of the sensor comes from the URDF forward kinematics of the measured joint angles
// and the sensor's mount on the flange, as on the robot; MuJoCo only provides the physics.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/rotation.h"
#include "sensors/wrench.h"

namespace omniumi::sim {

struct FtCalibrationOptions {
  int poses = 10;                 // >= 6
  double seconds_per_pose = 1.0;  // recording time per pose
  double move_seconds = 1.5;      // joint-space move between poses
  double settle_seconds = 1.0;    // wait before recording
  std::uint64_t seed = 0;
  std::string profile_path;  // sensor profile ("" = models/sensors/default.yaml)
};

struct FtSample {
  int pose;
  double t;
  core::Vector6d raw, compensated;  // sensor frame
};

struct FtCalibrationResult {
  sensors::PayloadParams identified, truth;  // truth: MuJoCo subtree beyond the sensing plane
  Eigen::Vector3d raw_spread = Eigen::Vector3d::Zero();  // N, per axis max - min of per-pose means
  Eigen::Vector3d compensated_spread = Eigen::Vector3d::Zero();
  std::vector<core::Vector6d> raw_means, compensated_means;  // per pose
  std::vector<FtSample> samples;
  double rms_residual = 0.0;
  int contacts = 0;  // contacts seen while recording (should be 0: nothing touches the gripper)
};

// Throws core::UserError for bad options (poses < 6, non-positive durations).
FtCalibrationResult RunFtCalibration(const FtCalibrationOptions& options,
                                     const std::function<void(int pose, int poses)>& progress = {});

}  // namespace omniumi::sim
