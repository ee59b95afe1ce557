#pragma once
// The one loop for both worlds, simulated side: every physics tick runs the robot's own
// scheduler (runtime::Scheduler: read -> update -> write at each task's rate) and then mj_step.
// On hardware the same scheduler runs against drivers and a real-time clock.

#include <functional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/status.h"
#include "hal/clock.h"
#include "runtime/scheduler.h"

namespace omniumi::sim {

using Stage = runtime::Stage;

// Simulated time read from mjData.
class SimClock final : public hal::Clock {
 public:
  explicit SimClock(const mjData* d) : d_(d) {}
  [[nodiscard]] double Now() const override { return d_->time; }

 private:
  const mjData* d_;
};

class Loop {
 public:
  // fn(t, dt): t = simulated time of this tick, dt = the task's own period (s).
  using TaskFn = runtime::Scheduler::TaskFn;

  Loop(const mjModel* m, mjData* d);

  // Adds a task running at rate_hz, in (0, physics rate] (else core::UserError naming the task).
  void Add(const std::string& name, Stage stage, double rate_hz, TaskFn fn) {
    scheduler_.Add(name, stage, rate_hz, std::move(fn));
  }

  // One physics tick: due tasks in stage order (and insertion order within a stage), then mj_step.
  void Tick();
  // Ticks until `seconds` of simulated time have passed (rounded to whole ticks).
  void Run(double seconds, const std::function<void()>& after_tick = {});

  [[nodiscard]] long ticks() const { return scheduler_.ticks(); }
  [[nodiscard]] double dt() const { return scheduler_.dt(); }
  // The robot-side scheduler the tasks run in (the runtime's stacks register here).
  [[nodiscard]] runtime::Scheduler& scheduler() { return scheduler_; }
  [[nodiscard]] const SimClock& clock() const { return clock_; }
  // Non-OK statuses returned by tasks: count and the first one ("task: message").
  [[nodiscard]] long faults() const { return scheduler_.faults(); }
  [[nodiscard]] const std::string& first_fault() const { return scheduler_.first_fault(); }

  // Wall time per task and in mj_step, from the loop's own timers (two steady_clock reads per
  // call: ~1 % of a tick), for the stage breakdown of `omniumi perf episode`.
  using TaskTime = runtime::Scheduler::TaskTime;
  [[nodiscard]] std::vector<TaskTime> task_times() const { return scheduler_.task_times(); }
  [[nodiscard]] double physics_seconds() const { return physics_s_; }
  // Called on every tick just before mj_step, after the tasks wrote their controls (e.g. to
  // record the states and controls the physics steps from). Empty = none.
  void SetBeforeStep(std::function<void(const mjModel*, const mjData*)> fn) {
    before_step_ = std::move(fn);
  }

 private:
  const mjModel* m_;
  mjData* d_;
  SimClock clock_;
  runtime::Scheduler scheduler_;
  double physics_s_ = 0.0;
  std::function<void(const mjModel*, const mjData*)> before_step_;
};

}  // namespace omniumi::sim
