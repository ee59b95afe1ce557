#pragma once
// A protocol log recorded from a simulated device, for the calibration tests.

#include <cstdint>
#include <string>

#include "calib/calibrate.h"

namespace omniumi::calib::testing {

inline Log Record(const std::string& protocol, std::uint64_t seed, const sim::TwinParams& device,
                  std::uint64_t device_seed) {
  Log l;
  l.script = MakeScript(protocol, seed);
  l.source = protocol + "#" + std::to_string(seed);
  SimOptions o;
  o.noise = true;
  o.device_seed = device_seed;
  l.streams = Simulate(l.script, device, o);
  return l;
}

}  // namespace omniumi::calib::testing
