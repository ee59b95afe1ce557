// Fuzz target: a tuning problem (YAML, `omniumi tune --problem FILE`) through tune::LoadProblem.
// A problem that loads must be one its objective can be computed for (every weighted term
// present). Anything but that or a core::UserError is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "core/status.h"
#include "fuzz_input.h"
#include "tune/problem.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = omniumi::fuzz::WriteInput(data, size, "yaml");
  try {
    const omniumi::tune::ProblemSpec s = omniumi::tune::LoadProblem(path);
    std::map<std::string, double> terms;
    for (const auto& [k, w] : s.weights) terms[k] = 1.0;
    (void)omniumi::tune::Objective(s, terms);
  } catch (const omniumi::core::UserError&) {
  }
  return 0;
}
