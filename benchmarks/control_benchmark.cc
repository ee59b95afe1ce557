// One 1 kHz control tick of the hardware-shared controllers for the 7-DoF arm, with a raw
// mj_step of the arm scene in the same run as the yardstick. Target: a hybrid impedance tick
// (DLS-IK step: FK + Jacobian; operational-space gains J^T K J; RNEA for C + g; torques and
// limits) below 20 us on this machine, so it fits a hardware control loop.
#include <benchmark/benchmark.h>

#include "control/bilateral_gripper.h"
#include "control/cartesian_impedance.h"
#include "control/hybrid_impedance.h"
#include "control/joint_impedance.h"
#include "control/virtual_target.h"
#include "sim/scene.h"

namespace omniumi {
namespace {

struct Arm {
  Arm()
      : cfg(sim::ResolveScene("arm_home")),
        robot(control::RobotModel::FromUrdfFile(cfg.arm->urdf, cfg.arm->base_link,
                                                cfg.arm->tip_link)),
        kin(robot) {
    state.Resize(7);
    cmd.Resize(7);
    state.q = Eigen::Map<const Eigen::VectorXd>(cfg.arm->home.data(), 7);
    state.qd.setConstant(0.1);
    control::ForwardKinematics(robot, kin, state.q);
    target = kin.tip_pose;
    target.translation().x() += 0.01;
  }
  sim::SceneConfig cfg;
  control::RobotModel robot;
  control::KinematicsData kin;
  hal::ArmState state;
  hal::ArmCommand cmd;
  Eigen::Isometry3d target;
};

void BM_HybridImpedanceTick(benchmark::State& st) {
  Arm a;
  control::HybridImpedanceController ctrl(a.robot, {});
  control::StiffnessSchedule schedule({});
  double t = 0;
  for (auto _ : st) {
    // The full per-tick path: virtual target from the policy's force, then the controller.
    (void)ctrl.SetTarget(
        control::ComputeVirtualTarget(schedule, a.target, Eigen::Vector3d(0, 0, 5)));
    benchmark::DoNotOptimize(ctrl.Update(t += 0.001, a.state, &a.cmd));
  }
}
BENCHMARK(BM_HybridImpedanceTick);

void BM_CartesianImpedanceTick(benchmark::State& st) {
  Arm a;
  control::CartesianImpedanceController ctrl(a.robot, {});
  (void)ctrl.SetTarget(a.target, Eigen::Vector3d::Constant(2000));
  double t = 0;
  for (auto _ : st) benchmark::DoNotOptimize(ctrl.Update(t += 0.001, a.state, &a.cmd));
}
BENCHMARK(BM_CartesianImpedanceTick);

void BM_JointImpedanceTick(benchmark::State& st) {
  Arm a;
  control::JointImpedanceController::Spec spec;
  spec.stiffness = Eigen::VectorXd::Constant(7, 600);
  spec.damping = Eigen::VectorXd::Constant(7, 50);
  spec.coriolis_compensation = true;
  control::JointImpedanceController ctrl(a.robot, spec);
  (void)ctrl.SetTarget(a.state.q, Eigen::VectorXd::Zero(7));
  double t = 0;
  for (auto _ : st) benchmark::DoNotOptimize(ctrl.Update(t += 0.001, a.state, &a.cmd));
}
BENCHMARK(BM_JointImpedanceTick);

void BM_BilateralGripperTick(benchmark::State& st) {
  control::BilateralGripper g({});
  hal::GripperState m, s;
  m.motor_angle = 0.2;
  s.motor_angle = 1.5;
  hal::GripperCommand mc, sc;
  double t = 0;
  for (auto _ : st) benchmark::DoNotOptimize(g.Update(t += 0.001, m, s, &mc, &sc));
}
BENCHMARK(BM_BilateralGripperTick);

}  // namespace
}  // namespace omniumi
