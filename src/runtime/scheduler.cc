#include "runtime/scheduler.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace omniumi::runtime {

namespace {
using Clock = std::chrono::steady_clock;
double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

Scheduler::Scheduler(double tick_s) : dt_(tick_s) {
  if (!(tick_s > 0.0) || !std::isfinite(tick_s))
    throw core::UserError("scheduler: base period " + std::to_string(tick_s) +
                          " s must be positive");
}

void Scheduler::Add(const std::string& name, Stage stage, double rate_hz, TaskFn fn) {
  const double base_hz = 1.0 / dt_;
  if (!(rate_hz > 0.0) || rate_hz > base_hz * (1.0 + 1e-9)) {
    throw core::UserError("loop task '" + name + "': rate " + std::to_string(rate_hz) +
                          " Hz must be in (0, " + std::to_string(base_hz) + "] Hz");
  }
  Task t{name, stage, rate_hz * dt_, 1.0 / rate_hz, std::move(fn)};
  // Keep stage order stable: insert after the last task of the same or an earlier stage.
  auto it = std::find_if(tasks_.begin(), tasks_.end(), [&](const Task& x) {
    return static_cast<int>(x.stage) > static_cast<int>(stage);
  });
  tasks_.insert(it, std::move(t));
}

void Scheduler::Tick(double t) {
  for (auto& task : tasks_) {
    // Due on the first tick at or after each multiple of the task period: tick k fires when
    // floor(k * rate * dt) advances. Exact for divisors of the base rate (every n-th tick),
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
  ++ticks_;
}

std::vector<Scheduler::TaskTime> Scheduler::task_times() const {
  std::vector<TaskTime> out;
  out.reserve(tasks_.size());
  for (const auto& t : tasks_) out.push_back({t.name, t.seconds, t.calls});
  return out;
}

}  // namespace omniumi::runtime
