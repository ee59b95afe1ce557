// Cost of one physics tick of each scene: raw mj_step of the bare model vs the twin (hal reads,
// controllers, writes, then mj_step), measured in the same run. The twin's overhead is
// TwinStep / RawStep of the same scene.
#include <benchmark/benchmark.h>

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
  sim::Twin twin(sim::ResolveScene(scene), sim::Twin::Options::WithSeed(1));
  for (auto _ : state) twin.loop().Tick();
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK_CAPTURE(BM_RawStep, arm_home, "arm_home");
BENCHMARK_CAPTURE(BM_TwinStep, arm_home, "arm_home");
BENCHMARK_CAPTURE(BM_RawStep, handheld_free, "handheld_free");
BENCHMARK_CAPTURE(BM_TwinStep, handheld_free, "handheld_free");

}  // namespace
}  // namespace omniumi
