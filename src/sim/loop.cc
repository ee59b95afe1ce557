#include "sim/loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace omniumi::sim {

namespace {
using Clock = std::chrono::steady_clock;
double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

Loop::Loop(const mjModel* m, mjData* d) : m_(m), d_(d), clock_(d), dt_(m->opt.timestep) {}

void Loop::Add(const std::string& name, Stage stage, double rate_hz, TaskFn fn) {
  const double physics_hz = 1.0 / dt_;
  if (!(rate_hz > 0.0) || rate_hz > physics_hz * (1.0 + 1e-9)) {
    throw core::UserError("loop task '" + name + "': rate " + std::to_string(rate_hz) +
                          " Hz must be in (0, " + std::to_string(physics_hz) + "] Hz");
  }
  Task t{name, stage, rate_hz * dt_, 1.0 / rate_hz, std::move(fn)};
  // Keep stage order stable: insert after the last task of the same or an earlier stage.
  auto it = std::find_if(tasks_.begin(), tasks_.end(), [&](const Task& x) {
    return static_cast<int>(x.stage) > static_cast<int>(stage);
  });
  tasks_.insert(it, std::move(t));
}

void Loop::Tick() {
  const double t = d_->time;
  for (auto& task : tasks_) {
    // Due on the first tick at or after each multiple of the task period: tick k fires when
    // floor(k * rate * dt) advances. Exact for divisors of the physics rate (every n-th tick),
    // and for other rates (30 Hz at 1 kHz) the long-run rate is exact with <= 1 tick of jitter.
    const auto k = static_cast<double>(ticks_);
    const bool due = ticks_ == 0 || std::floor(k * task.ticks_per_tick + 1e-9) !=
                                        std::floor((k - 1.0) * task.ticks_per_tick + 1e-9);
    if (!due) continue;
    const auto t0 = Clock::now();
    const core::Status s = task.fn(t, task.period_s);
    task.seconds += Seconds(Clock::now() - t0);
    ++task.calls;
    if (!s.ok()) {
      if (faults_++ == 0) first_fault_ = task.name + ": " + s.message();
    }
  }
  if (before_step_) before_step_(m_, d_);
  const auto t0 = Clock::now();
  mj_step(m_, d_);
  physics_s_ += Seconds(Clock::now() - t0);
  ++ticks_;
}

std::vector<Loop::TaskTime> Loop::task_times() const {
  std::vector<TaskTime> out;
  out.reserve(tasks_.size());
  for (const auto& t : tasks_) out.push_back({t.name, t.seconds, t.calls});
  return out;
}

void Loop::Run(double seconds, const std::function<void()>& after_tick) {
  const auto n = static_cast<long>(std::llround(seconds / dt_));
  for (long i = 0; i < n; ++i) {
    Tick();
    if (after_tick) after_tick();
  }
}

}  // namespace omniumi::sim
