#pragma once
// Kinematics and dynamics algorithms over a RobotModel (free functions, Pinocchio style).
// KinematicsData holds every buffer, sized once by its constructor: the functions below do not
// allocate and can run in a 1 kHz control loop.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "control/robot_model.h"

namespace omniumi::control {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

struct KinematicsData {
  explicit KinematicsData(const RobotModel& model);

  // Filled by ForwardKinematics: pose of each chain body (dim njoints) and of the tip, in the
  // base frame; joint positions per chain joint (mimic resolved).
  std::vector<Eigen::Isometry3d> body_pose;
  Eigen::Isometry3d tip_pose = Eigen::Isometry3d::Identity();
  Eigen::VectorXd joint_position;  // dim njoints
  // Buffers for Jacobian and RNEA.
  Matrix6Xd jacobian;     // 6 x nq, linear rows first, base frame
  Eigen::VectorXd tau;    // dim nq
  Eigen::VectorXd zeros;  // dim nq, always zero
  std::vector<Eigen::Vector3d> axis_w, origin_w, com_w, omega, alpha, acc_o, force, moment;
  Eigen::VectorXd joint_velocity, joint_acceleration;  // dim njoints
  // The same for the model's mimic bodies (dim mimic_bodies().size()): poses filled by
  // ForwardKinematics, the rest by RNEA (mimic_force/moment: the wrench each passes to its
  // parent, about its joint origin).
  std::vector<Eigen::Isometry3d> mimic_pose;
  std::vector<Eigen::Vector3d> mimic_axis_w, mimic_force, mimic_moment;
};

// Poses of all chain bodies, the mimic bodies and the tip for q (dim nq).
void ForwardKinematics(const RobotModel& model, KinematicsData& data, const Eigen::VectorXd& q);

// Geometric Jacobian of the tip frame origin (6 x nq: [v; omega] in the base frame).
// Requires ForwardKinematics with the same q first.
const Matrix6Xd& TipJacobian(const RobotModel& model, KinematicsData& data);

// Recursive Newton-Euler inverse dynamics: tau = M(q) qdd + C(q, qd) qd + g(q), all dim nq,
// gravity from model.gravity(). Runs its own forward kinematics.
const Eigen::VectorXd& Rnea(const RobotModel& model, KinematicsData& data, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);

// g(q): RNEA with zero velocity and acceleration.
const Eigen::VectorXd& GravityTorques(const RobotModel& model, KinematicsData& data,
                                      const Eigen::VectorXd& q);

}  // namespace omniumi::control
