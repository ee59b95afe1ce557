#pragma once
// The one loop for both worlds, simulated side: every physics tick runs
//   read (hardware -> state) -> update (sensors, controllers, at their own rates) -> write
// and then mj_step. A task fires on the first physics tick at or after each multiple of its
// period, so a 30 Hz camera and a 1 kHz controller fire at exact, reproducible ticks. On
// hardware the same read/update/write objects run against drivers and a real-time clock.

#include <functional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/status.h"
#include "hal/clock.h"

namespace omniumi::sim {

enum class Stage { kRead = 0, kUpdate = 1, kWrite = 2 };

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
  using TaskFn = std::function<core::Status(double t, double dt)>;

  Loop(const mjModel* m, mjData* d);

  // Adds a task running at rate_hz, in (0, physics rate] (else core::UserError naming the task).
  void Add(const std::string& name, Stage stage, double rate_hz, TaskFn fn);

  // One physics tick: due tasks in stage order (and insertion order within a stage), then mj_step.
  void Tick();
  // Ticks until `seconds` of simulated time have passed (rounded to whole ticks).
  void Run(double seconds, const std::function<void()>& after_tick = {});

  [[nodiscard]] long ticks() const { return ticks_; }
  [[nodiscard]] double dt() const { return dt_; }
  [[nodiscard]] const SimClock& clock() const { return clock_; }
  // Non-OK statuses returned by tasks: count and the first one ("task: message").
  [[nodiscard]] long faults() const { return faults_; }
  [[nodiscard]] const std::string& first_fault() const { return first_fault_; }

  // Wall time per task and in mj_step, from the loop's own timers (two steady_clock reads per
  // call: ~1 % of a tick), for the stage breakdown of `omniumi perf episode`.
  struct TaskTime {
    std::string name;
    double seconds = 0.0;
    long calls = 0;
  };
  [[nodiscard]] std::vector<TaskTime> task_times() const;
  [[nodiscard]] double physics_seconds() const { return physics_s_; }
  // Called on every tick just before mj_step, after the tasks wrote their controls (e.g. to
  // record the states and controls the physics steps from). Empty = none.
  void SetBeforeStep(std::function<void(const mjModel*, const mjData*)> fn) {
    before_step_ = std::move(fn);
  }

 private:
  struct Task {
    std::string name;
    Stage stage;
    double ticks_per_tick;  // task periods per physics tick (rate * dt), <= 1
    double period_s;
    TaskFn fn;
    double seconds = 0.0;
    long calls = 0;
  };
  const mjModel* m_;
  mjData* d_;
  SimClock clock_;
  double dt_;
  std::vector<Task> tasks_;
  long ticks_ = 0;
  long faults_ = 0;
  std::string first_fault_;
  double physics_s_ = 0.0;
  std::function<void(const mjModel*, const mjData*)> before_step_;
};

}  // namespace omniumi::sim
