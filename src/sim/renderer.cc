#include "sim/renderer.h"

#include <algorithm>

#include "core/rng.h"
#include "core/status.h"
#include "sim/mujoco_errors.h"

namespace omniumi::sim {

using core::UserError;

RenderSettings RenderSettings::Preset(const std::string& name) {
  RenderSettings s;
  if (name == "fast") return s;
  if (name == "quality") {
    s.shadows = true;
    s.reflections = true;
    s.multisamples = 4;
    return s;
  }
  throw UserError("--quality: unknown preset '" + name + "' (expected fast or quality)");
}

namespace {

// What mjr_makeContext uploads or sizes from the model, besides texture pixels (Rebind uploads
// those): the offscreen buffer, meshes, height fields, skins, texture sizes, and the settings.
std::uint64_t ContextSignature(const mjModel* m, GlBackend backend, const RenderSettings& s) {
  std::uint64_t h = 14695981039346656037ULL;
  const auto mix = [&h](const void* p, std::size_t n) { h = core::Fnv1a(p, n, h); };
  const auto ints = [&](const int* p, int n) { mix(p, sizeof(int) * static_cast<std::size_t>(n)); };
  const auto floats = [&](const float* p, int n) {
    mix(p, sizeof(float) * static_cast<std::size_t>(n));
  };
  const int head[] = {static_cast<int>(backend),
                      s.shadows,
                      s.reflections,
                      s.multisamples,
                      m->vis.global.offwidth,
                      m->vis.global.offheight,
                      m->vis.quality.shadowsize,
                      m->nmesh,
                      m->nmeshvert,
                      m->nmeshface,
                      m->nhfield,
                      m->nhfielddata,
                      m->nskin,
                      m->nskinvert,
                      m->nskinface,
                      m->ntex,
                      m->ntexdata};
  ints(head, static_cast<int>(sizeof head / sizeof head[0]));
  floats(m->mesh_vert, 3 * m->nmeshvert);
  ints(m->mesh_face, 3 * m->nmeshface);
  floats(m->hfield_data, m->nhfielddata);
  mix(m->hfield_size, sizeof(mjtNum) * 4 * static_cast<std::size_t>(m->nhfield));
  floats(m->skin_vert, 3 * m->nskinvert);
  ints(m->tex_width, m->ntex);
  ints(m->tex_height, m->ntex);
  ints(m->tex_type, m->ntex);
  for (int g = 0; g < m->ngeom; ++g)  // plane grids are built at their size
    if (m->geom_type[g] == mjGEOM_PLANE) mix(m->geom_size + 3 * g, 3 * sizeof(mjtNum));
  return h;
}

}  // namespace

Renderer::Renderer(const mjModel* m, GlBackend backend, const RenderSettings& settings)
    : signature_(ContextSignature(m, backend, settings)), settings_(settings) {
  InstallMujocoHandlers();
  model_.reset(mj_copyModel(nullptr, m));
  model_->vis.quality.offsamples = settings.multisamples;
  gl_ = std::make_unique<GlContext>(backend);
  mjv_defaultScene(&scn_);
  mjv_defaultOption(&opt_);
  mjv_defaultCamera(&cam_);
  mjr_defaultContext(&con_);
  mjv_makeScene(model_.get(), &scn_, 4000);
  mjr_makeContext(model_.get(), &con_, mjFONTSCALE_100);
  ready_ = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN)
    throw UserError(std::string("--gl ") + GlBackendName(backend) +
                    ": the offscreen framebuffer is not supported by this OpenGL");
  scn_.flags[mjRND_SHADOW] = settings.shadows ? 1 : 0;
  scn_.flags[mjRND_REFLECTION] = settings.reflections ? 1 : 0;
  scn_.stereo = mjSTEREO_NONE;
}

Renderer::~Renderer() {
  if (ready_) {
    gl_->MakeCurrent();
    mjr_freeContext(&con_);
  }
  mjv_freeScene(&scn_);
}

void Renderer::CheckFits(int width, int height, const std::string& what) const {
  if (width < 1 || height < 1)
    throw UserError(what + ": size " + std::to_string(width) + " x " + std::to_string(height) +
                    " must be positive");
  if (width > con_.offWidth || height > con_.offHeight)
    throw UserError(what + ": " + std::to_string(width) + " x " + std::to_string(height) +
                    " exceeds the offscreen buffer " + std::to_string(con_.offWidth) + " x " +
                    std::to_string(con_.offHeight) +
                    " (raise <visual><global offwidth offheight> in the scene, or render smaller)");
}

void Renderer::Begin() { gl_->MakeCurrent(); }

void Renderer::UploadTexture(int texid, const unsigned char* rgb) {
  mjModel* m = model_.get();
  if (texid < 0 || texid >= m->ntex) throw std::logic_error("UploadTexture: no such texture");
  const auto n = static_cast<size_t>(3 * m->tex_width[texid] * m->tex_height[texid]);
  std::copy(rgb, rgb + n, m->tex_rgb + m->tex_adr[texid]);
  Begin();
  mjr_uploadTexture(m, &con_, texid);
}

void Renderer::UpdateScene(mjData* d, bool headlight) {
  Begin();
  mjv_updateScene(model_.get(), d, &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  if (!headlight) {
    int n = 0;
    for (int i = 0; i < scn_.nlight; ++i)
      if (scn_.lights[i].headlight == 0) scn_.lights[n++] = scn_.lights[i];
    scn_.nlight = n;
  }
}

void Renderer::Draw(const PinholeView& v, int frame_height) {
  const Eigen::Vector3d fwd = v.R_world_cam.col(2), up = -v.R_world_cam.col(1);
  for (auto& c : scn_.camera) {
    for (int i = 0; i < 3; ++i) {
      c.pos[i] = static_cast<float>(v.p_world[i]);
      c.forward[i] = static_cast<float>(fwd[i]);
      c.up[i] = static_cast<float>(up[i]);
    }
    c.frustum_near = static_cast<float>(v.znear);
    c.frustum_far = static_cast<float>(v.zfar);
    c.frustum_center = static_cast<float>(0.5 * (v.u0 + v.u1) * v.znear);
    c.frustum_bottom = static_cast<float>(-v.v1 * v.znear);
    c.frustum_top = static_cast<float>(-v.v0 * v.znear);
  }
  const mjrRect rect{v.x, frame_height - v.y - v.h, v.w, v.h};
  mjr_render(rect, &scn_, &con_);
}

void Renderer::DrawMujocoCamera(mjData* d, int camera_id, int width, int height) {
  Begin();
  mjvCamera cam;
  if (camera_id >= 0) {
    mjv_defaultCamera(&cam);
    cam.type = mjCAMERA_FIXED;
    cam.fixedcamid = camera_id;
  } else {
    mjv_defaultFreeCamera(model_.get(), &cam);
  }
  mjv_updateScene(model_.get(), d, &opt_, nullptr, &cam, mjCAT_ALL, &scn_);
  mjr_render(mjrRect{0, 0, width, height}, &scn_, &con_);
}

void Renderer::Read(int width, int height, unsigned char* rgb, float* depth) {
  mjr_readPixels(rgb, depth, mjrRect{0, 0, width, height}, &con_);
}

bool Renderer::Serves(const mjModel* m, GlBackend backend, const RenderSettings& settings) const {
  return ContextSignature(m, backend, settings) == signature_;
}

void Renderer::Rebind(const mjModel* m) {
  model_.reset(mj_copyModel(nullptr, m));
  model_->vis.quality.offsamples = settings_.multisamples;
  Begin();
  for (int i = 0; i < model_->ntex; ++i) mjr_uploadTexture(model_.get(), &con_, i);
}

std::unique_ptr<Renderer> RendererPool::Take(const mjModel* m, GlBackend backend,
                                             const RenderSettings& settings) {
  for (auto it = kept_.begin(); it != kept_.end(); ++it) {
    if (!(*it)->Serves(m, backend, settings)) continue;
    std::unique_ptr<Renderer> r = std::move(*it);
    kept_.erase(it);
    r->Rebind(m);
    ++reused_;
    return r;
  }
  ++made_;
  return std::make_unique<Renderer>(m, backend, settings);
}

void RendererPool::Give(std::unique_ptr<Renderer> renderer) {
  // One per scene is what a worker needs; beyond a few, the oldest goes.
  constexpr std::size_t kKeep = 4;
  if (kept_.size() >= kKeep) kept_.erase(kept_.begin());
  kept_.push_back(std::move(renderer));
}

}  // namespace omniumi::sim
