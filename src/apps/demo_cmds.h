#pragma once
// `omniumi demo-quality`: the demonstration-quality study (demo/study.h); `omniumi demo-stats`:
// the reference policies' demonstration statistics (tasks/demo_stats.h), which registers its own
// subcommand.

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "apps/command.h"

namespace omniumi::app {

struct DemoQualityArgs {
  int seeds = 20, threads = 0, ablation_seeds = 5;
  std::uint64_t seed = 0;
  bool no_ablations = false, no_plot = false;
  std::string out;
};
int CmdDemoQuality(const DemoQualityArgs& a);

// Adds `demo-stats` to `app`; its entry of *commands runs it when CLI11 parsed it.
void RegisterDemoStatsCommand(CLI::App* app, Commands* commands);

// Add `demo-quality` to the app.
void RegisterDemoQualityCommand(CLI::App* app, Commands* commands);

}  // namespace omniumi::app
