// Fuzz target: MJCF text through sim::LoadModelFromString (MuJoCo's compiler under our error and
// warning handlers, then our checks of timestep, gravity, masses and inertias), then ten steps
// of the model. Anything but a model whose state stays finite or stops with a MuJoCo error or
// warning we report, or a core::UserError, is a finding. libmujoco itself is Debian's build, not
// instrumented.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/status.h"
#include "sim/model.h"
#include "sim/mujoco_errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const omniumi::sim::ModelPtr m = omniumi::sim::LoadModelFromString(xml, "fuzz.xml");
    const omniumi::sim::DataPtr d = omniumi::sim::MakeData(m.get());
    for (int i = 0; i < 10; ++i) mj_step(m.get(), d.get());
  } catch (const omniumi::core::UserError&) {
  } catch (const omniumi::sim::MujocoError&) {
  }
  return 0;
}
