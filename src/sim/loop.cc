#include "sim/loop.h"

#include <chrono>
#include <cmath>

namespace omniumi::sim {

namespace {
using Clock = std::chrono::steady_clock;
double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

Loop::Loop(const mjModel* m, mjData* d) : m_(m), d_(d), clock_(d), scheduler_(m->opt.timestep) {}

void Loop::Tick() {
  scheduler_.Tick(d_->time);
  if (before_step_) before_step_(m_, d_);
  const auto t0 = Clock::now();
  mj_step(m_, d_);
  physics_s_ += Seconds(Clock::now() - t0);
}

void Loop::Run(double seconds, const std::function<void()>& after_tick) {
  const auto n = static_cast<long>(std::llround(seconds / scheduler_.dt()));
  for (long i = 0; i < n; ++i) {
    Tick();
    if (after_tick) after_tick();
  }
}

}  // namespace omniumi::sim
