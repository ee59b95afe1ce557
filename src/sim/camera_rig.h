#pragma once
// The device's cameras as loop tasks: the wrist fisheye and the depth camera render at their
// profile rates (never per physics step) into the latest-frame buffers a policy reads.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/cameras.h"
#include "sim/loop.h"
#include "sim/renderer.h"
#include "sim/sensor_models.h"

namespace omniumi::sim {

struct CameraFrame {
  double stamp = -1.0;  // s, when it was rendered (-1: none yet)
  long count = 0;       // frames rendered so far
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // fisheye: width x height x 3, top-down
  std::vector<float> depth;        // depth: width x height metres, 0 = invalid
};

class CameraRig {
 public:
  struct Spec {
    bool fisheye = true, depth = true;
    GlBackend backend = GlBackend::kOsmesa;
    RenderSettings settings;
    FisheyeProfile fisheye_profile;
    DepthProfile depth_profile;
    std::string fisheye_camera = "fisheye_mount", depth_camera = "depth_mount";
    std::uint64_t seed = 0, episode = 0;
  };
  // Makes the renderer (on the calling thread, which then runs the loop) and adds the tasks.
  CameraRig(const mjModel* m, mjData* d, Loop* loop, const Spec& spec,
            const std::string& model_name);
  [[nodiscard]] const CameraFrame& fisheye() const { return fisheye_frame_; }
  [[nodiscard]] const CameraFrame& depth() const { return depth_frame_; }
  [[nodiscard]] Renderer& renderer() { return *renderer_; }

 private:
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<SimFisheyeCamera> fisheye_;
  std::unique_ptr<SimDepthCamera> depth_;
  CameraFrame fisheye_frame_, depth_frame_;
};

}  // namespace omniumi::sim
