#include "runtime/arm_stack.h"

#include <stdexcept>

#include "runtime/control_log.h"

namespace omniumi::runtime {

ArmStack::ArmStack(hal::Arm* arm, control::RobotModel* robot, const Spec& spec, const FtInput* ft)
    : arm_(arm), robot_(robot), spec_(spec) {
  state_.Resize(robot_->nq());
  if (ft != nullptr) {  // before a Cartesian path appends the tool: the mount is on the tip
    ft_ = ft->sensor;
    ft_pose_ = std::make_unique<ChainPose>(*robot_, ft->mount);
  }
  command_.Resize(robot_->nq());
  if (spec.controller == "joint") {
    joint_ = std::make_unique<control::JointImpedanceController>(*robot_, spec.joint);
    (void)joint_->SetTarget(spec.home, Eigen::VectorXd::Zero(robot_->nq()));
    return;
  }
  const control::ExecutionPath path = control::ParseExecutionPath(spec.controller);
  robot_->AppendToolFrame(spec.tool);
  exec_ = control::MakeExecution(path, *robot_, spec.execution);
  control::KinematicsData kin(*robot_);
  control::ForwardKinematics(*robot_, kin, spec.home);
  (void)exec_->SetTarget(kin.tip_pose, spec.cartesian_stiffness);
}

ArmStack::~ArmStack() = default;

void ArmStack::Register(Scheduler* s) {
  scheduler_ = s;
  s->Add("arm.read", Stage::kRead, spec_.rate_hz, [this](double t, double) {
    const hal::Status st = arm_->Read(t, &state_);
    if (ft_pose_) ft_pose_->Push(state_);
    if (log_ != nullptr) log_->arm.push_back(state_);
    return st;
  });
  if (joint_) {
    s->Add("arm.joint_impedance", Stage::kUpdate, spec_.rate_hz,
           [this](double t, double) { return joint_->Update(t, state_, &command_); });
  } else {
    s->Add("arm." + spec_.controller, Stage::kUpdate, spec_.rate_hz,
           [this](double t, double) { return UpdateCartesian(t); });
  }
  s->Add("arm.write", Stage::kWrite, spec_.rate_hz, [this](double t, double) {
    if (log_ != nullptr) log_->arm_tau.push_back(command_.tau);
    return arm_->Write(t, command_);
  });
}

core::Status ArmStack::UpdateCartesian(double t) {
  // External force for the admittance path: the F/T reading in the base frame, tared on the
  // first tick (payload identification and gravity compensation replace the tare later).
  if (ft_ != nullptr) {
    (void)ft_->Read(t, &ft_sample_);
    (void)ft_pose_->ReadInBase(t, &T_base_sensor_);
    const Eigen::Vector3d f = -(T_base_sensor_.linear() * ft_sample_.w.head<3>());
    if (scheduler_->ticks() <= 1) ft_tare_ = f;  // tick 0 still has zero torques applied
    f_ext_ = f - ft_tare_;
  }
  return exec_->Update(t, state_, f_ext_, &command_);
}

std::optional<Eigen::Isometry3d> ArmStack::TcpPose() {
  if (!exec_) return std::nullopt;
  if (!tcp_kin_) tcp_kin_ = std::make_unique<control::KinematicsData>(*robot_);
  control::ForwardKinematics(*robot_, *tcp_kin_, state_.q);
  return tcp_kin_->tip_pose;
}

core::Status ArmStack::SetTarget(const Eigen::Isometry3d& T_base_tcp,
                                 const Eigen::Vector3d& stiffness) {
  if (!exec_) throw std::logic_error("ArmStack::SetTarget: the arm runs joint impedance");
  return exec_->SetTarget(T_base_tcp, stiffness);
}

}  // namespace omniumi::runtime
