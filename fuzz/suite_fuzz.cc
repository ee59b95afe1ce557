// Fuzz target: a benchmark suite file (YAML) through bench::LoadSuite, which checks every row's
// task, policy and parameters as a run would. A suite that loads must serialise to run.json and
// back unchanged and expand into its episode jobs; anything but that or a core::UserError is a
// finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "bench/suite.h"
#include "core/status.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = omniumi::fuzz::WriteInput(data, size, "yaml");
  try {
    const omniumi::bench::Suite s = omniumi::bench::LoadSuite(path);
    const std::string text = s.ToJson().dump();  // run.json: throws on text that is not UTF-8
    if (omniumi::bench::Suite::FromJson(nlohmann::json::parse(text)).ToJson().dump() != text) {
      std::fprintf(stderr, "fuzz_suite: run.json does not survive its own round trip\n");
      std::abort();
    }
    if (omniumi::bench::AllJobs(s).size() != static_cast<std::size_t>(s.total_episodes())) {
      std::fprintf(stderr, "fuzz_suite: the jobs do not add up to the episodes\n");
      std::abort();
    }
  } catch (const omniumi::core::UserError&) {
  }
  return 0;
}
