#pragma once
// Plain data exchanged through the hardware abstraction layer. Sizes are fixed at construction
// (Resize) so that read()/write() in the real-time loop never allocate.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace omniumi::hal {

// Joint-space state of an arm; dims n = Arm::dof().
struct ArmState {
  double stamp = 0.0;            // s, time the sample was taken
  Eigen::VectorXd q;             // rad, dim n
  Eigen::VectorXd qd;            // rad/s, dim n
  Eigen::VectorXd tau_measured;  // N m, joint torque sensors (commanded torque where none), dim n
  void Resize(Eigen::Index n) {
    q.setZero(n);
    qd.setZero(n);
    tau_measured.setZero(n);
  }
};

// Joint torque command; dim n.
struct ArmCommand {
  Eigen::VectorXd tau;  // N m
  void Resize(Eigen::Index n) { tau.setZero(n); }
};

// A motorised gripper (or the master trigger of the bilateral pair) seen from its motor:
// theta is the motor angle after the gearbox, positive closing; width is the finger opening.
struct GripperState {
  double stamp = 0.0;            // s
  double motor_angle = 0.0;      // rad, 0 = fully open
  double motor_velocity = 0.0;   // rad/s
  double motor_current = 0.0;    // A, as the current sensor reports it
  double current_command = 0.0;  // A, the current the driver applies (after its limit)
  double width = 0.0;            // m, distance between the finger pads (master: 0)
};

// Current command to the motor driver (current-controlled motor: torque = k_tau * current).
struct GripperCommand {
  double motor_current = 0.0;  // A
};

// Raw 6-axis reading in the sensor frame: [force (N); torque (N m)].
struct WrenchSample {
  double stamp = 0.0;
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
};

// A tracked pose (e.g. the handheld device's tracking frame) in the tracker's world frame.
struct PoseSample {
  double stamp = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  bool valid = false;
};

// An 8-bit image or float depth image in caller-owned storage (row-major, top row first).
struct ImageView {
  int width = 0;
  int height = 0;
  int channels = 0;              // 3 for RGB, 1 for depth
  unsigned char* rgb = nullptr;  // width*height*channels bytes, or null
  float* depth = nullptr;        // metres, width*height, or null
};

}  // namespace omniumi::hal
