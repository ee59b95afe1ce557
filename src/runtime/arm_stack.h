#pragma once
// The arm as a robot program wires it: the joint reads, the controller the scene names (joint
// impedance, or a Cartesian execution path with the virtual target), its home target, the F/T
// tare for the admittance path's external force, and the torque writes, as scheduler tasks at
// the arm's rate. The devices are hal interfaces (sim::MujocoArm in the twin).

#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "control/execution.h"
#include "control/joint_impedance.h"
#include "control/kinematics.h"
#include "control/robot_model.h"
#include "hal/devices.h"
#include "runtime/chain_pose.h"
#include "runtime/scheduler.h"

namespace omniumi::runtime {
struct ControlLog;
}  // namespace omniumi::runtime

namespace omniumi::runtime {

class ArmStack {
 public:
  struct Spec {
    // "joint", or a Cartesian execution path (control::ParseExecutionPath: hybrid, cartesian,
    // admittance).
    std::string controller = "joint";
    Eigen::VectorXd home;  // rad, the joint angles the arm holds until a target is set
    double rate_hz = 1000.0;
    control::JointImpedanceController::Spec joint;           // the "joint" controller
    control::ExecutionSpecs execution;                       // the Cartesian paths
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // TCP in the chain's tip frame
    Eigen::Vector3d cartesian_stiffness = Eigen::Vector3d::Constant(1000.0);  // home target's
  };
  // The F/T sensor on the flange: its raw readings, and where it sits on the chain (its pose
  // comes from the FK of the joint readings, ft_pose()).
  struct FtInput {
    hal::ForceTorqueSensor* sensor = nullptr;
    ChainPose::Spec mount;
  };
  // robot: the URDF chain, not owned (a Cartesian path appends spec.tool to it). ft: the F/T
  // for the external force of the admittance path (null: none). Throws core::UserError for an
  // unknown controller.
  ArmStack(hal::Arm* arm, control::RobotModel* robot, const Spec& spec,
           const FtInput* ft = nullptr);
  ~ArmStack();

  // "arm.read" (read), "arm.joint_impedance" or "arm.<path>" (update), "arm.write" (write).
  void Register(Scheduler* scheduler);
  // When set, every read state and written torque is appended (recording; allocates).
  void SetLog(ControlLog* log) { log_ = log; }

  [[nodiscard]] bool cartesian() const { return exec_ != nullptr; }
  // The TCP in the base frame from the FK of the measured joint angles (Cartesian paths).
  [[nodiscard]] std::optional<Eigen::Isometry3d> TcpPose();
  // TCP target and translational stiffness of the Cartesian path (a logic error on "joint").
  core::Status SetTarget(const Eigen::Isometry3d& T_base_tcp, const Eigen::Vector3d& stiffness);
  [[nodiscard]] const hal::ArmState& state() const { return state_; }
  [[nodiscard]] const hal::ArmCommand& command() const { return command_; }
  // The F/T's force in the base frame less its tare (the admittance path's input).
  [[nodiscard]] const Eigen::Vector3d& external_force() const { return f_ext_; }
  // The F/T sensor's pose in the world from the FK of the joint readings (null without an F/T):
  // the sensing pipeline's orientation source.
  [[nodiscard]] hal::PoseTracker* ft_pose() { return ft_pose_.get(); }

 private:
  core::Status UpdateCartesian(double t);
  hal::Arm* arm_;
  control::RobotModel* robot_;
  Spec spec_;
  hal::ForceTorqueSensor* ft_ = nullptr;
  std::unique_ptr<ChainPose> ft_pose_;
  Scheduler* scheduler_ = nullptr;
  ControlLog* log_ = nullptr;
  std::unique_ptr<control::JointImpedanceController> joint_;
  std::unique_ptr<control::CartesianExecution> exec_;
  std::unique_ptr<control::KinematicsData> tcp_kin_;
  hal::ArmState state_;
  hal::ArmCommand command_;
  hal::WrenchSample ft_sample_;
  Eigen::Isometry3d T_base_sensor_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d ft_tare_ = Eigen::Vector3d::Zero(), f_ext_ = Eigen::Vector3d::Zero();
};

}  // namespace omniumi::runtime
