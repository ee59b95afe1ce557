#pragma once
// Time sources. The loop takes its time from a Clock; controllers never read a clock themselves
// (they take t as an argument). SteadyClock is the hardware clock; the simulator provides one
// that returns simulated time.

namespace omniumi::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  // Seconds since the clock's epoch (monotonic).
  [[nodiscard]] virtual double Now() const = 0;
};

// Monotonic wall clock (std::chrono::steady_clock) for hardware loops and wall-time reports.
class SteadyClock final : public Clock {
 public:
  SteadyClock();
  [[nodiscard]] double Now() const override;

 private:
  double epoch_;
};

}  // namespace omniumi::hal
