#pragma once
// `omniumi run --task`: one episode of a benchmark task with a policy.

#include <cstdint>
#include <string>
#include <vector>

#include "apps/command.h"

namespace omniumi::app {

struct TaskRunArgs {
  std::string task, policy, json, video, gains, gl = "osmesa";
  std::uint64_t seed = 0;
  bool trace = false;
  std::vector<std::string> params;  // key=value
};
int CmdRunTask(const TaskRunArgs& a);
// `omniumi perf episode`: whole episodes against their bare physics, with the stage breakdown.
struct PerfEpisodeArgs {
  std::string task, policy, json, gl = "osmesa";  // task/policy "": every task, every reference
  std::uint64_t seed = 3;
  bool every_frame = false;      // render every camera frame at its tick (the old way), to compare
  bool read_images = false;      // the policy also reads fisheye and depth every control period
  bool plain_rendering = false;  // draw every geom in every view, lit (before the lean path)
  bool warm = false;  // time the episode as a benchmark worker runs it (after one, pool shared)
};
int CmdPerfEpisode(const PerfEpisodeArgs& a);
// Lines for `omniumi list`.
std::string DescribeTasks();

// Add `episode` to `perf` (`omniumi perf episode`).
void RegisterPerfEpisodeCommand(CLI::App* perf, Commands* commands);

}  // namespace omniumi::app
