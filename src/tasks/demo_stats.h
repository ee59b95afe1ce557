#pragma once
// Demonstration statistics: the numbers a modality-free reference policy takes "from the
// demonstrations", computed from episodes of the with-modality reference policy on training seeds
// (`omniumi demo-stats`), written to models/policies/demo_stats.yaml, which the policies load for
// their defaults (each one is also a --param). Each statistic is measured from what the
// demonstrations record (the observations and actions of every control period, as the dataset's
// on_step sees them), in the quantity the modality-free policy then commands:
//   bottle_measured_squeeze_m   ref-grasp-force: the encoder width at the stall less the encoder
//                               width while the bottle is in the air (what a width-only
//                               demonstration keeps of the squeeze) -> ref-no-grasp-force commands
//                               the stall width less this;
//   bottle_command_squeeze_m    ref-grasp-force: the stall width less the commanded width in the
//                               air -> ref-demo-command commands the stall width less this;
//   cup_release_opening_m       ref-tactile: the width commanded when the inner cup dropped (the
//                               episode's inner_drop_time_s: a demonstration's video shows it)
//                               less the start command -> ref-no-tactile opens its command by
//                               this;
//   whiteboard_press_depth_m    ref-wrench: the TCP below its commanded pose on the fitted board
//                               (vertically, as ref-no-wrench commands it) while the pad presses ->
//                               ref-no-wrench commands the TCP this far below the fitted board.
// Each value is the median over episodes of the episode's value (its median over the periods
// the statistic is read in).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tasks/action.h"

namespace omniumi::tasks {

// One control period of a demonstration: the observation the action follows and the action.
struct DemoStep {
  double t = 0.0;
  double width = 0.0, command = 0.0;                // m: the encoder width, the width commanded now
  double grasp_force = 0.0;                         // N, the motor-current estimate
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N, compensated F/T force (TCP frame)
  Eigen::Isometry3d T_start_tcp = Eigen::Isometry3d::Identity();   // TCP in the start frame
  Eigen::Isometry3d T_base_start = Eigen::Isometry3d::Identity();  // start TCP in the base
  Action action;
};
using DemoTrace = std::vector<DemoStep>;

// The bottle closing's stall rule (ref-no-grasp-force's and ref-demo-command's): the command is
// well inside the measured width and the width stopped moving.
bool GraspStalled(double width, double last_width, double command);

// Per-episode values (NaN where the episode does not show the event: no stall, no release, no
// press).
struct BottleSqueeze {
  double measured = 0.0, command = 0.0;  // m
};
BottleSqueeze BottleSqueezeOf(const DemoTrace& trace);
double CupReleaseOpeningOf(const DemoTrace& trace, double drop_time_s);  // m
double PressDepthOf(const DemoTrace& trace);                             // m

struct DemoStatistic {
  std::string key, task, policy, doc;
  double value = 0.0, lo = 0.0, hi = 0.0;  // median and range over the episodes that show it
  int episodes = 0;                        // how many did
};

struct DemoStats {
  std::uint64_t seed = 0;  // training seeds seed .. seed + episodes - 1, every task
  int episodes = 0;
  std::vector<DemoStatistic> stats;
  // core::UserError naming the key when there is none.
  [[nodiscard]] double Get(const std::string& key) const;
};

// The statistics' keys, tasks and demonstrating policies, in file order.
const std::vector<DemoStatistic>& DemoStatisticKeys();

// Runs `episodes` episodes of each demonstrating policy from `seed` (default parameters and
// randomisation) on `threads` workers; the result is the same for any thread count.
// `progress(done, total)` after each episode (from a worker; serialised).
DemoStats ComputeDemoStats(std::uint64_t seed, int episodes, int threads,
                           const std::function<void(int, int)>& progress = {});

// The file's text (YAML; `command` is recorded as the way to remake it) and its parse
// (core::UserError naming `where` and what is wrong).
std::string FormatDemoStats(const DemoStats& stats, const std::string& command);
DemoStats ParseDemoStats(const std::string& text, const std::string& where);

// <data dir>/models/policies/demo_stats.yaml, loaded once (core::UserError when it is missing or
// malformed).
std::string DemoStatsPath();
const DemoStats& DefaultDemoStats();

}  // namespace omniumi::tasks
