// Cost of one physics tick of each scene: raw mj_step of the bare model vs the twin (hal reads,
// controllers, writes, then mj_step), measured in the same run. The twin's overhead is
// TwinStep / RawStep of the same scene. Also one 1 kHz arm control tick
// (FK + Jacobian + RNEA + impedance law) on its own.
#include <benchmark/benchmark.h>

#include "control/joint_impedance.h"
#include "control/kinematics.h"
#include "sim/mujoco_errors.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace omniumi {
namespace {

void BM_RawStep(benchmark::State& state, const char* scene) {
  const sim::SceneConfig cfg = sim::ResolveScene(scene);
  sim::InstallMujocoHandlers();
  auto m = sim::LoadModel(cfg.mjcf_path);
  auto d = sim::MakeData(m.get());
  if (!cfg.keyframe.empty())
    mj_resetDataKeyframe(m.get(), d.get(), mj_name2id(m.get(), mjOBJ_KEY, cfg.keyframe.c_str()));
  for (auto _ : state) mj_step(m.get(), d.get());
  state.SetItemsProcessed(state.iterations());
}

void BM_TwinStep(benchmark::State& state, const char* scene) {
  sim::Twin twin(sim::ResolveScene(scene), {1});
  for (auto _ : state) twin.loop().Tick();
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK_CAPTURE(BM_RawStep, arm_home, "arm_home");
BENCHMARK_CAPTURE(BM_TwinStep, arm_home, "arm_home");
BENCHMARK_CAPTURE(BM_RawStep, handheld_free, "handheld_free");
BENCHMARK_CAPTURE(BM_TwinStep, handheld_free, "handheld_free");

void BM_ArmControlTick(benchmark::State& state) {
  const auto cfg = sim::ResolveScene("arm_home");
  const auto robot =
      control::RobotModel::FromUrdfFile(cfg.arm->urdf, cfg.arm->base_link, cfg.arm->tip_link);
  control::KinematicsData kin(robot);
  control::JointImpedanceController::Spec spec;
  spec.stiffness = Eigen::VectorXd::Constant(7, 600);
  spec.damping = Eigen::VectorXd::Constant(7, 50);
  spec.coriolis_compensation = true;
  control::JointImpedanceController ctrl(robot, spec);
  hal::ArmState s;
  s.Resize(7);
  s.q = Eigen::Map<const Eigen::VectorXd>(cfg.arm->home.data(), 7);
  s.qd.setConstant(0.1);
  hal::ArmCommand cmd;
  cmd.Resize(7);
  (void)ctrl.SetTarget(s.q, Eigen::VectorXd::Zero(7));
  double t = 0;
  for (auto _ : state) {
    control::ForwardKinematics(robot, kin, s.q);
    benchmark::DoNotOptimize(control::TipJacobian(robot, kin).data());
    benchmark::DoNotOptimize(ctrl.Update(t += 0.001, s, &cmd));
  }
}
BENCHMARK(BM_ArmControlTick);

}  // namespace
}  // namespace omniumi
