// Fuzz target: a controller gains file (YAML, `--gains`) through sim::ParseGains. Gains that load
// must write back (GainsToYaml, what `omniumi tune` saves as best.yaml) into a file that loads to
// the same text again; anything but that or a core::UserError is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/status.h"
#include "sim/gains.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const omniumi::sim::Gains g = omniumi::sim::ParseGains(text, "fuzz.yaml");
    const std::string saved = omniumi::sim::GainsToYaml(g, "saved");
    const std::string again =
        omniumi::sim::GainsToYaml(omniumi::sim::ParseGains(saved, "saved.yaml"), "saved");
    if (again != saved) {
      std::fprintf(stderr, "fuzz_gains: saved gains do not load back to themselves\n");
      std::abort();
    }
  } catch (const omniumi::core::UserError&) {
  }
  return 0;
}
