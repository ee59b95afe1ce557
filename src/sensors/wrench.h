#pragma once
// External-wrench processing shared with the hardware (paper eq. wrench_compensation_main):
//   w_ee = T_s->ee (w_raw - w_grav(R))
//
// Conventions. A wrench is [force (N); torque (N m)]. w_raw is the load on the sensor's tool
// side in the sensor frame, as an F/T transducer reports it: at rest it reads the tool's weight
// (pointing down in the world) plus the sensor bias. After compensation, the wrench is the
// external wrench acting on the tool (environment -> tool): a table pushing the tool up reads
// +z in the world, which is the sign the virtual target's f uses.
//
// Gravity model of the payload (tool beyond the sensing plane) with mass m and centre of mass c
// (sensor frame), for the sensor orientation R = R_world_sensor and gravity g_world:
//   f_g = m R^T g_world,  tau_g = c x f_g,   w_raw(static) = [f_g + b_f; tau_g + b_t].
// Payload identification solves for the 10 unknowns (m, m c, b_f, b_t), linear per static pose
// (6 equations each), by least squares over N >= 2 non-parallel orientations (N >= 6 advised).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/rotation.h"
#include "core/status.h"
#include "sensors/low_pass_filter.h"

namespace omniumi::sensors {

using core::Vector6d;

struct PayloadParams {
  double mass = 0.0;                                      // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          // m, sensor frame
  Eigen::Vector3d force_bias = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d torque_bias = Eigen::Vector3d::Zero();  // N m
};

// Static load of the payload plus bias, sensor frame.
Vector6d PayloadWrench(const PayloadParams& p, const Eigen::Matrix3d& R_world_sensor,
                       const Eigen::Vector3d& g_world);

// Moves a wrench from the sensor frame to the end-effector frame: T_sensor_ee is the pose of the
// EE (e.g. TCP) frame in the sensor frame. Torques are taken about the EE origin.
Vector6d TransformWrench(const Eigen::Isometry3d& T_sensor_ee, const Vector6d& w_sensor);

// Least-squares payload identification from static poses.
class PayloadIdentifier {
 public:
  explicit PayloadIdentifier(const Eigen::Vector3d& g_world = {0.0, 0.0, -9.81}) : g_(g_world) {}
  // One static pose: the sensor orientation and the mean raw reading there.
  void AddPose(const Eigen::Matrix3d& R_world_sensor, const Vector6d& w_raw);
  [[nodiscard]] int poses() const { return static_cast<int>(rows_.size() / 6); }
  // Throws core::UserError when the poses do not determine the payload (fewer than 2, or all
  // orientations about one gravity direction).
  [[nodiscard]] PayloadParams Solve() const;
  // RMS residual of the last Solve over all equations (N and N m mixed).
  [[nodiscard]] double rms_residual() const { return rms_; }

 private:
  Eigen::Vector3d g_;
  std::vector<Eigen::Matrix<double, 1, 10>> rows_;
  std::vector<double> rhs_;
  mutable double rms_ = 0.0;
};

// The 1 kHz compensation step: w_ee = T_s->ee (w_raw - w_grav(R)), then a Butterworth low-pass.
// Allocation- and exception-free Update(); a non-finite input keeps the last output and returns
// a kInvalidArgument status.
class WrenchCompensator {
 public:
  struct Spec {
    PayloadParams payload;
    Eigen::Isometry3d T_sensor_ee = Eigen::Isometry3d::Identity();
    Eigen::Vector3d g_world{0.0, 0.0, -9.81};
    double cutoff_hz = 50.0;
    double rate_hz = 1000.0;
  };
  explicit WrenchCompensator(const Spec& spec);
  // w_ee in the EE frame; also the external wrench rotated to the world (force, torque about the
  // EE origin) through `world`.
  core::Status Update(const Eigen::Matrix3d& R_world_sensor, const Vector6d& w_raw, Vector6d* w_ee);
  [[nodiscard]] const Spec& spec() const { return spec_; }
  // New payload parameters (e.g. after re-taring the bias); the filter keeps its state.
  void SetPayload(const PayloadParams& payload) { spec_.payload = payload; }

 private:
  Spec spec_;
  ButterworthLowPass<6> filter_;
  Vector6d last_ = Vector6d::Zero();
};

}  // namespace omniumi::sensors
