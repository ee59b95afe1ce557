#pragma once
// `omniumi run --scene`: a scene's twin run for a time, with an optional CSV log of the joint
// positions (and the flange, in arm scenes), an optional video of one camera rendered at the
// video's rate as a loop task (never per physics step), and the flange's drift from its start
// pose (the arm scenes' holding test).

#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "sim/gains.h"
#include "sim/scene_config.h"

namespace omniumi::sim {

struct SceneRunOptions {
  double seconds = 1.0;
  std::uint64_t seed = 0;
  std::string controller;              // the arm's controller ("": the scene's)
  const Gains* gains = nullptr;        // overriding the scene's (--gains)
  std::ostream* log = nullptr;         // CSV: time, qpos0.., flange_x/y/z; a row per tick and at t0
  std::string video;                   // output path (.mp4, .webm, .avi); "" for none
  std::string video_camera = "third";  // third (640 x 480) or fisheye (the sensor profile's)
  std::string gl = "osmesa", quality = "fast";
  double video_fps = 30.0;
  // Called at each tenth of the run: (fraction done, simulated time).
  std::function<void(double, double)> progress;
};

struct SceneRunResult {
  std::string controller;  // the arm's controller ("" without an arm)
  double simulated_s = 0.0, wall_s = 0.0, timestep = 0.0;
  long ticks = 0;
  std::optional<double> max_drift_m, final_drift_m;  // flange from its start (arm scenes)
  int warnings = 0;
  std::string warning_summary;
  long faults = 0;
  std::string first_fault;
  long video_frames = 0;  // the video is committed (written whole) when the run returns
};

// Throws core::UserError for what the caller gave wrong (a controller in a scene without an arm,
// a bad video path or camera); the video file appears only if the whole run succeeded.
SceneRunResult RunScene(const SceneConfig& cfg, const SceneRunOptions& o);

}  // namespace omniumi::sim
