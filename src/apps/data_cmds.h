#pragma once
// `omniumi record` (datasets from task episodes) and `omniumi replay` (a recorded raw log
// through the shared sensor models, without MuJoCo).

#include <cstdint>
#include <string>
#include <vector>

#include "apps/command.h"

namespace omniumi::app {

struct RecordArgs {
  std::string task, policy, out, gl = "osmesa";
  std::vector<std::string> params;
  std::string gains;
  std::uint64_t seed = 0;
  int episodes = 1;
  bool no_rgb = false, no_depth = false;
  double noise_pos = 0.0, noise_rot = 0.0, noise_width = 0.0, noise_tau = 0.5;
  std::uint64_t noise_seed = 0;
  int depth_downsample = 1;
};
int CmdRecord(const RecordArgs& a);

struct ReplayArgs {
  std::string log, csv;
  int demo = 0;
};
int CmdReplay(const ReplayArgs& a);

// Add `record` and `replay` to the app.
void RegisterRecordCommand(CLI::App* app, Commands* commands);
void RegisterReplayCommand(CLI::App* app, Commands* commands);

}  // namespace omniumi::app
