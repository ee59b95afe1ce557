// Fuzz target: a scene config (YAML, scenes/*.yaml) through each of its loaders: the scene
// (sim::LoadSceneConfig, which also reads the gripper parameters it names), gripper parameters
// and the bilateral gripper's spec. Relative paths resolve as in scenes/ (fuzz_input.h). Anything
// but a config or a core::UserError is a finding.
#include <cstddef>
#include <cstdint>

#include "core/status.h"
#include "fuzz_input.h"
#include "sim/scene_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = omniumi::fuzz::WriteInput(data, size, "yaml");
  try {
    (void)omniumi::sim::LoadSceneConfig(path);
  } catch (const omniumi::core::UserError&) {
  }
  try {
    (void)omniumi::sim::LoadGripperParams(path);
  } catch (const omniumi::core::UserError&) {
  }
  try {
    (void)omniumi::sim::LoadBilateralSpec(path);
  } catch (const omniumi::core::UserError&) {
  }
  return 0;
}
