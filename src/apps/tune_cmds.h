#pragma once
// `omniumi tune`: controller gain tuning in simulation (tune/tuner.h).

#include <cstdint>
#include <string>

#include "apps/command.h"

namespace omniumi::app {

struct TuneArgs {
  std::string problem, algorithm, out;
  std::string device;           // a gains file whose twin: section is the device tuned for
  int budget = 0, threads = 0;  // 0: the problem's budget; one thread per core
  std::uint64_t seed = 0;
  bool list = false, no_plot = false;
};
int CmdTune(const TuneArgs& a);

// Add `tune` to the app.
void RegisterTuneCommand(CLI::App* app, Commands* commands);

}  // namespace omniumi::app
