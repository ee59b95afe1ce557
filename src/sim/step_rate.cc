#include "sim/step_rate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "sim/model.h"
#include "sim/physics_state.h"
#include "sim/sensing.h"
#include "sim/sensor_models.h"
#include "sim/twin.h"

namespace omniumi::sim {
namespace {

using Clock = std::chrono::steady_clock;

struct TwinUnderTest {
  explicit TwinUnderTest(const SceneConfig& cfg)
      : twin(cfg, Twin::Options::WithSeed(0)),
        sensing(twin.model(), twin.data(), &twin.loop(), Spec(cfg), cfg.mjcf_path) {
    if (cfg.gripper) twin.SetGripperWidth(cfg.gripper->params.width_open);
  }
  static SensingStack::Spec Spec(const SceneConfig& cfg) {
    SensingStack::Spec ss;
    ss.profile = LoadSensorProfile(DefaultSensorProfilePath());
    if (cfg.gripper) ss.gripper = cfg.gripper->params;
    return ss;
  }
  Twin twin;
  SensingStack sensing;
};

double Seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

StepRates MeasureStepRates(const SceneConfig& cfg, double seconds) {
  StepRates r;
  std::vector<PhysicsState> snaps;
  {
    TwinUnderTest t(cfg);
    const long every = std::max(1L, std::lround(0.1 / t.twin.model()->opt.timestep));
    long tick = 0;
    t.twin.Run(seconds, [&] {
      if (tick++ % every == 0) snaps.push_back(PhysicsState::Take(t.twin.model(), t.twin.data()));
    });
  }
  {
    TwinUnderTest t(cfg);
    t.twin.Run(0.05);  // the first ticks (warm-up) untimed
    const long ticks0 = t.twin.loop().ticks();
    const auto t0 = Clock::now();
    t.twin.Run(seconds);
    r.twin_ticks = t.twin.loop().ticks() - ticks0;
    r.twin = static_cast<double>(r.twin_ticks) / Seconds(t0);
  }
  const ModelPtr m = LoadModel(cfg.mjcf_path);
  const DataPtr d = MakeData(m.get());
  const long per = std::max(1L, std::lround(0.1 / m->opt.timestep));
  const auto t0 = Clock::now();
  for (const PhysicsState& s : snaps) {
    s.Restore(m.get(), d.get());
    for (long i = 0; i < per; ++i) mj_step(m.get(), d.get());
    r.raw_steps += per;
  }
  r.raw = static_cast<double>(r.raw_steps) / Seconds(t0);
  return r;
}

}  // namespace omniumi::sim
