#pragma once
// Offscreen rendering over MuJoCo's mjr_* API: one GL context (gl_context.h), one mjvScene and one
// mjrContext, owned by the thread that made them. A frame is UpdateScene (geometry from mjData,
// once) -> one or more views drawn into the offscreen buffer -> one Read.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include "sim/gl_context.h"
#include "sim/model.h"

namespace omniumi::sim {

// Shadows, multisampling and reflections dominate software-rendering cost (README "Cameras").
struct RenderSettings {
  bool shadows = false;
  bool reflections = false;
  int multisamples = 0;
  // Leave out the work that cannot change a pixel: opaque geoms wholly outside a view (a
  // conservative bounding-sphere test against its frustum), opaque planes drawn after the other
  // opaque geoms (so the depth test rejects the floor under the table before shading it), and
  // depth views drawn unlit and untextured without the transparent geoms, which never write
  // depth. The pixels are those of the plain path, bit for bit (tests/sim/camera_test.cc). Not
  // applied with shadows or reflections, where geoms outside a view shade or mirror into it.
  bool lean = true;
  [[nodiscard]] bool Lean() const { return lean && !shadows && !reflections; }
  // "fast" (the default: benchmarks, policies) or "quality" (figures); else core::UserError.
  static RenderSettings Preset(const std::string& name);
};

// A pinhole view. The camera frame follows OpenCV (x right, y down, z forward); [u0,u1]x[v0,v1]
// is the window of the tangent plane (x/z, y/z) it covers; x,y,w,h its pixel rectangle with
// top-down rows inside a frame of the given height. (u1-u0)/(v1-v0) must equal w/h.
struct PinholeView {
  Eigen::Matrix3d R_world_cam = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
  double u0 = -1, u1 = 1, v0 = -1, v1 = 1;
  double znear = 0.01, zfar = 20.0;  // m
  int x = 0, y = 0, w = 0, h = 0;
};

// Where a task paints its surface state (e.g. ink on a board) as texture pixels: a Renderer, or
// a recording of them for rendering later (sim/film.h).
class TextureSink {
 public:
  virtual ~TextureSink() = default;
  // The model whose textures are painted (texture sizes: tex_width x tex_height x 3).
  [[nodiscard]] virtual const mjModel* model() const = 0;
  // Replaces texture `texid`'s RGB pixels.
  virtual void UploadTexture(int texid, const unsigned char* rgb) = 0;
};

class Renderer final : public TextureSink {
 public:
  // Copies the model (so the settings can change its offscreen options) and makes the context.
  // core::UserError if the backend cannot start.
  Renderer(const mjModel* m, GlBackend backend, const RenderSettings& settings);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  [[nodiscard]] int buffer_width() const { return con_.offWidth; }
  [[nodiscard]] int buffer_height() const { return con_.offHeight; }
  [[nodiscard]] GlBackend backend() const { return gl_->backend(); }
  [[nodiscard]] const std::string& gl_description() const { return gl_->description(); }
  [[nodiscard]] const mjModel* model() const override { return model_.get(); }
  // core::UserError "<what>: W x H exceeds the offscreen buffer ..." when it does not fit.
  void CheckFits(int width, int height, const std::string& what) const;

  // Scene geometry from d. headlight=false drops the camera-attached light (cube-map faces must
  // share one lighting).
  void UpdateScene(mjData* d, bool headlight);
  // Draws a view of the scene last updated.
  void Draw(const PinholeView& view, int frame_height);
  // Draws a view whose colour is not read: the depth buffer holds what Draw leaves there.
  void DrawDepth(const PinholeView& view, int frame_height);
  // Draws through a MuJoCo camera (fixed camera id, or -1 for the model's free camera) into the
  // w x h rectangle at the buffer's origin; geometry from d.
  void DrawMujocoCamera(mjData* d, int camera_id, int width, int height);
  // Replaces texture `texid`'s RGB pixels (tex_width x tex_height x 3, as in the model) in the
  // renderer's model copy and on the GPU, e.g. a task's changing surface state.
  void UploadTexture(int texid, const unsigned char* rgb) override;
  // Reads the w x h rectangle at the origin; rows bottom-up (OpenGL). Either pointer may be null.
  void Read(int width, int height, unsigned char* rgb, float* depth);

  // Whether the GPU-side context (meshes, height fields, skins, texture sizes, buffer size) made
  // for this renderer's model serves m too, e.g. another episode's randomisation of one scene.
  [[nodiscard]] bool Serves(const mjModel* m, GlBackend backend,
                            const RenderSettings& settings) const;
  // Takes m's copy in place of the model and uploads all of m's textures (resetting what a task
  // painted); the GL context and mjr context stay. Requires Serves(m, ...).
  void Rebind(const mjModel* m);

  // Geoms the lean settings left out of views, and geoms drawn, so far.
  [[nodiscard]] long geoms_skipped() const { return skipped_; }
  [[nodiscard]] long geoms_drawn() const { return drawn_; }

 private:
  void Begin();
  // Fills the scene's geoms for one view from all_ (lean settings only); false when a depth-only
  // view cannot tell which geoms write depth (a plane seen edge-on): draw it the plain way.
  bool Select(const PinholeView& view, bool depth_only);
  void Render(const PinholeView& view, int frame_height);
  bool lean_ = false;
  bool unlit_depth_ = false;  // lean, no skybox (the unlit path leaves it out), no multisampling
  std::vector<mjvGeom> all_;  // the scene's geoms as last updated (lean settings only)
  long skipped_ = 0, drawn_ = 0;
  std::uint64_t signature_ = 0;
  ModelPtr model_;
  RenderSettings settings_;
  std::unique_ptr<GlContext> gl_;
  mjvScene scn_{};
  mjrContext con_{};
  mjvOption opt_{};
  mjvCamera cam_{};
  bool ready_ = false;
};

// Renderers kept for reuse on one thread (a benchmark worker's): making one costs ~0.2 s on
// OSMesa, nearly all of it mjr_makeContext's uploads, while an episode reads a few frames. Take
// gives a kept renderer that Serves the model (rebound to it), else a new one; Give keeps one
// for later. Not thread-safe: one pool per thread, destroyed on that thread.
class RendererPool {
 public:
  std::unique_ptr<Renderer> Take(const mjModel* m, GlBackend backend,
                                 const RenderSettings& settings);
  void Give(std::unique_ptr<Renderer> renderer);
  [[nodiscard]] long made() const { return made_; }
  [[nodiscard]] long reused() const { return reused_; }

 private:
  std::vector<std::unique_ptr<Renderer>> kept_;
  long made_ = 0, reused_ = 0;
};

// z-buffer value (0..1) -> metric depth along the optical axis for a perspective projection.
inline float LinearDepth(float z, double znear, double zfar) {
  return static_cast<float>(znear / (1.0 - z * (1.0 - znear / zfar)));
}

}  // namespace omniumi::sim
