// Fuzz target: a sensor profile (YAML, `--sensor-profile`) through sim::LoadSensorProfile. Anything
// but a profile or a core::UserError is a finding.
#include <cstddef>
#include <cstdint>

#include "core/status.h"
#include "fuzz_input.h"
#include "sim/sensor_models.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = omniumi::fuzz::WriteInput(data, size, "yaml");
  try {
    (void)omniumi::sim::LoadSensorProfile(path);
  } catch (const omniumi::core::UserError&) {
  }
  return 0;
}
