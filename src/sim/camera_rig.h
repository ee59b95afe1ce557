#pragma once
// The device's cameras as loop tasks: the wrist fisheye and the depth camera take a frame at each
// tick of their profile rates (never per physics step) into the latest-frame buffers a policy
// reads. A frame taken is stamped and counted at its tick, as on the device, but rendered only
// when its pixels are read: the tick keeps the render state (sim/render_state.h), and the first
// rgb()/depth() call draws it. The pixels equal those of rendering at the tick (tested); the
// depth noise of frame n is frame n's whatever was rendered before it (sensors/depth_camera.h).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/cameras.h"
#include "sim/loop.h"
#include "sim/model.h"
#include "sim/render_state.h"
#include "sim/renderer.h"
#include "sim/sensor_models.h"

namespace omniumi::sim {

class CameraFrame {
 public:
  double stamp = -1.0;  // s, when it was taken (-1: none yet)
  long count = 0;       // frames taken so far
  int width = 0, height = 0;
  // fisheye: width x height x 3, top-down; rendered on first access after a tick took it, on the
  // thread that runs the loop.
  [[nodiscard]] const std::vector<unsigned char>& rgb() const {
    Develop();
    return rgb_;
  }
  // depth: width x height metres, 0 = invalid; rendered on first access like rgb().
  [[nodiscard]] const std::vector<float>& depth() const {
    Develop();
    return depth_;
  }
  // For frames filled from elsewhere (a policy server's observation).
  std::vector<unsigned char>& mutable_rgb() { return rgb_; }
  std::vector<float>& mutable_depth() { return depth_; }
  // Taken but not rendered yet.
  [[nodiscard]] bool pending() const { return pending_; }

 private:
  friend class CameraRig;
  void Develop() const {
    if (pending_) {
      pending_ = false;
      develop_();
    }
  }
  std::vector<unsigned char> rgb_;
  std::vector<float> depth_;
  mutable bool pending_ = false;
  std::function<void()> develop_;
};

class CameraRig final : public TextureSink {
 public:
  struct Spec {
    bool fisheye = true, depth = true;
    GlBackend backend = GlBackend::kOsmesa;
    RenderSettings settings;
    FisheyeProfile fisheye_profile;
    DepthProfile depth_profile;
    std::string fisheye_camera = "fisheye_mount", depth_camera = "depth_mount";
    std::uint64_t seed = 0, episode = 0;
    // Render every frame at its tick instead of when read (the reference the tests compare to).
    bool render_every_frame = false;
    // Take the renderer from here and give it back at the end (null: make one).
    RendererPool* renderers = nullptr;
  };
  // Makes the renderer (on the calling thread, which then runs the loop) and adds the tasks.
  CameraRig(const mjModel* m, mjData* d, Loop* loop, const Spec& spec,
            const std::string& model_name);
  ~CameraRig() override;
  CameraRig(const CameraRig&) = delete;
  CameraRig& operator=(const CameraRig&) = delete;
  [[nodiscard]] const CameraFrame& fisheye() const { return fisheye_frame_; }
  [[nodiscard]] const CameraFrame& depth() const { return depth_frame_; }
  [[nodiscard]] Renderer& renderer() { return *renderer_; }

  // TextureSink: a task's surface textures for the renderer; a fisheye frame taken before the
  // change is rendered first, with the textures it was taken with.
  [[nodiscard]] const mjModel* model() const override { return renderer_->model(); }
  void UploadTexture(int texid, const unsigned char* rgb) override;

  // What the cameras cost (wall seconds on this thread) and did, for the episode's stage timers.
  struct Timing {
    double render_s = 0.0;  // drawing, read-back, remap and depth linearisation
    double noise_s = 0.0;   // the depth noise model
    double take_s = 0.0;    // copying the render state at the ticks
    long taken = 0, rendered = 0;
  };
  [[nodiscard]] Timing timing() const;
  // Frames the cameras did not deliver (profile fisheye.faults / depth.faults), and the drop
  // events, over both cameras.
  [[nodiscard]] long dropped() const { return fisheye_drops_.dropped + depth_drops_.dropped; }
  [[nodiscard]] long drop_events() const {
    return fisheye_drops_.events.events() + depth_drops_.events.events();
  }

 private:
  // A camera's drop events (seeded): Drop(t) says whether the frame of the tick at t is lost.
  struct Drops {
    Drops(const CameraFaultProfile& p, std::uint64_t seed, std::uint64_t episode, const char* cam)
        : events(p.rate_hz, p.duration_s,
                 core::Rng(seed, episode, std::string("camera_drops/") + cam)) {}
    bool Drop(double t) {
      const bool lost = events.Active(t);
      dropped += lost ? 1 : 0;
      return lost;
    }
    core::PoissonEvents events;
    long dropped = 0;
  };
  // A tick: stamp and count the frame, keep its render state (or draw it now when eager).
  void Take(double t, CameraFrame* frame, RenderState* state, double* taken_at);
  void DevelopFisheye();
  void DevelopDepth();
  const mjModel* m_;
  mjData* live_;
  DataPtr scratch_;  // the taken states are drawn from here
  bool eager_;
  RendererPool* pool_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<SimFisheyeCamera> fisheye_;
  std::unique_ptr<SimDepthCamera> depth_;
  CameraFrame fisheye_frame_, depth_frame_;
  RenderState fisheye_state_, depth_state_;
  double fisheye_t_ = 0.0, depth_t_ = 0.0;
  Drops fisheye_drops_, depth_drops_;
  double render_s_ = 0.0, take_s_ = 0.0;
  long taken_ = 0, rendered_ = 0;
};

}  // namespace omniumi::sim
