#include "hal/clock.h"

#include <chrono>

namespace omniumi::hal {
namespace {
double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

SteadyClock::SteadyClock() : epoch_(SteadySeconds()) {}
double SteadyClock::Now() const { return SteadySeconds() - epoch_; }

}  // namespace omniumi::hal
