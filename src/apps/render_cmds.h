#pragma once
// `omniumi render` and `omniumi perf render`: offscreen images of a scene's cameras, and their
// frame rates against a raw MuJoCo render of the same size.

#include <cstdint>
#include <string>

#include "apps/command.h"

namespace omniumi::app {

struct RenderArgs {
  std::string scene, camera = "fisheye", out, gl = "osmesa", quality = "fast", profile;
  int width = 0, height = 0;  // 0: the profile's size (third-person: 640 x 480)
  double at = 0.5;            // s of simulated time before the frame
  std::uint64_t seed = 0;
};
int CmdRender(const RenderArgs& a);

struct PerfRenderArgs {
  std::string scene = "handheld_block", json, gl = "osmesa", quality = "fast", profile;
  int width = 0, height = 0;  // 0: the profile's fisheye size
  int frames = 200;
};
int CmdPerfRender(const PerfRenderArgs& a);

// Add `render` to the app and `render` to `perf` (`omniumi perf render`).
void RegisterRenderCommand(CLI::App* app, Commands* commands);
void RegisterPerfRenderCommand(CLI::App* perf, Commands* commands);

}  // namespace omniumi::app
