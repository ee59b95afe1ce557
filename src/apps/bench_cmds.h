#pragma once
// `omniumi bench` (suites over seeds on all cores, crash-safe results, the regression gate, MPI
// and shards, videos and report.html), `omniumi merge` (shards into one run), `omniumi report`
// (report.html anew) and `omniumi perf step` (twin vs raw MuJoCo stepping, episodes/s at 1 and 2
// threads).

#include <cstdint>
#include <string>
#include <vector>

#include "apps/command.h"

namespace omniumi::app {

struct BenchArgs {
  std::string suite, out, baseline, shard, only, gains, gl = "osmesa";
  int episodes = 0, threads = 0;  // threads 0: one per core
  bool has_seed = false;
  std::uint64_t seed = 0;
  std::vector<std::string> params;
  std::vector<std::string> sweeps;  // KEY=v1,v2,...: each a grid axis
  bool resume = false, update_baseline = false, no_plot = false;
  double alpha = 0.05;
  std::string videos = "failures", video_size = "320x240";
  int videos_per_row = 2;
  std::vector<std::string> video_cameras = {"third"};
  double video_fps = 15.0;
};
int CmdBench(const BenchArgs& a);

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out, baseline;
  double alpha = 0.05;
  int videos_per_row = 2;  // videos kept per row of the merged run (the shards' failures)
};
int CmdMerge(const MergeArgs& a);

struct ReportArgs {
  std::string dir, baseline;
  double alpha = 0.05;
};
int CmdReport(const ReportArgs& a);

struct PerfStepArgs {
  std::string json, suite = "ci";
  double seconds = 2.0;  // simulated seconds stepped per scene and repetition
  int episodes = 0;      // > 0: episodes per row of the suite for episodes/s
  bool no_suite = false;
};
int CmdPerfStep(const PerfStepArgs& a);

// Add `bench`, `merge` and `report` to the app, and `step` to `perf`.
void RegisterBenchCommand(CLI::App* app, Commands* commands);
void RegisterMergeCommand(CLI::App* app, Commands* commands);
void RegisterReportCommand(CLI::App* app, Commands* commands);
void RegisterPerfStepCommand(CLI::App* perf, Commands* commands);

}  // namespace omniumi::app
