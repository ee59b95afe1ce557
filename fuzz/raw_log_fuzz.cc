// Fuzz target: an HDF5 dataset's raw device log (data/demo_0/raw) through data::LoadReplayLog
// and data::Replay, and its control log through data::LoadControlLog (its settings' JSON
// included), as `omniumi replay` reads and plays them. Anything but a replay or a
// core::UserError is a finding. libhdf5 itself is Debian's build, not instrumented.
#include <cstddef>
#include <cstdint>

#include "core/status.h"
#include "data/control_log_io.h"
#include "data/dataset.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = omniumi::fuzz::WriteInput(data, size, "hdf5");
  try {
    const omniumi::data::ReplayLog log = omniumi::data::LoadReplayLog(path, 0);
    (void)omniumi::data::Replay(log);
    if (omniumi::data::HasControlLog(path, 0)) (void)omniumi::data::LoadControlLog(path, 0);
  } catch (const omniumi::core::UserError&) {
  }
  return 0;
}
