#pragma once
// `omniumi demo-quality`: the demonstration-quality study (demo/study.h).

#include <cstdint>
#include <string>

namespace omniumi::app {

struct DemoQualityArgs {
  int seeds = 20, threads = 0, ablation_seeds = 5;
  std::uint64_t seed = 0;
  bool no_ablations = false, no_plot = false;
  std::string out;
};
int CmdDemoQuality(const DemoQualityArgs& a);

}  // namespace omniumi::app
