#pragma once
// The fixed-rate scheduler a robot runs, with no physics in it: every base tick runs
//   read (hardware -> state) -> update (sensors, controllers, at their own rates) -> write
// A task fires on the first base tick at or after each multiple of its period, so a 30 Hz
// camera and a 1 kHz controller fire at exact, reproducible ticks. On hardware the base tick
// comes from a real-time clock; in the twin sim::Loop ticks it and then steps the physics
// (ros2_control's controller manager: read/update/write around hardware it does not know).

#include <functional>
#include <string>
#include <vector>

#include "core/status.h"

namespace omniumi::runtime {

enum class Stage { kRead = 0, kUpdate = 1, kWrite = 2 };

class Scheduler {
 public:
  // fn(t, dt): t = time of this tick, dt = the task's own period (s).
  using TaskFn = std::function<core::Status(double t, double dt)>;

  // tick_s: the base period (s), > 0 (the fastest rate a task may have is 1 / tick_s).
  explicit Scheduler(double tick_s);

  // Adds a task running at rate_hz, in (0, base rate] (else core::UserError naming the task).
  void Add(const std::string& name, Stage stage, double rate_hz, TaskFn fn);

  // One base tick at time t: the due tasks in stage order (insertion order within a stage).
  // The tick count advances at the end, so a task sees ticks() == its own tick's index.
  void Tick(double t);

  [[nodiscard]] long ticks() const { return ticks_; }
  [[nodiscard]] double dt() const { return dt_; }
  // Non-OK statuses returned by tasks: count and the first one ("task: message").
  [[nodiscard]] long faults() const { return faults_; }
  [[nodiscard]] const std::string& first_fault() const { return first_fault_; }

  // Wall time per task from the scheduler's own timers (two steady_clock reads per call: ~1 %
  // of a tick), for the stage breakdown of `omniumi perf episode`.
  struct TaskTime {
    std::string name;
    double seconds = 0.0;
    long calls = 0;
  };
  [[nodiscard]] std::vector<TaskTime> task_times() const;

 private:
  struct Task {
    std::string name;
    Stage stage;
    double ticks_per_tick;  // task periods per base tick (rate * dt), <= 1
    double period_s;
    TaskFn fn;
    double seconds = 0.0;
    long calls = 0;
  };
  double dt_;
  std::vector<Task> tasks_;
  long ticks_ = 0;
  long faults_ = 0;
  std::string first_fault_;
};

}  // namespace omniumi::runtime
