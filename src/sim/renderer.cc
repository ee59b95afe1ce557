#include "sim/renderer.h"

#include <algorithm>
#include <cmath>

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
                      s.Lean(),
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
  lean_ = settings.Lean();
  bool skybox = false;
  for (int i = 0; i < model_->ntex; ++i) skybox = skybox || model_->tex_type[i] == mjTEXTURE_SKYBOX;
  // Multisampled, the segmentation pass (which turns multisampling off) would rasterise depth at
  // the pixel centres only.
  unlit_depth_ = lean_ && !skybox && settings.multisamples == 0;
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
  if (lean_) all_.assign(scn_.geoms, scn_.geoms + scn_.ngeom);
}

namespace {

// A radius about pos that holds all of a model geom (false: not a primitive or mesh, or no
// bound known). The sum of the three sizes bounds every primitive whatever the size convention.
bool BoundingRadius(const mjvGeom& g, float* r) {
  if (g.objtype != mjOBJ_GEOM) return false;
  switch (g.type) {
    case mjGEOM_SPHERE:
    case mjGEOM_CAPSULE:
    case mjGEOM_ELLIPSOID:
    case mjGEOM_CYLINDER:
    case mjGEOM_BOX:
    case mjGEOM_MESH:
      break;
    default:
      return false;
  }
  const float sum = std::fabs(g.size[0]) + std::fabs(g.size[1]) + std::fabs(g.size[2]);
  if (g.type == mjGEOM_MESH && !(g.modelrbound > 0)) return false;
  *r = std::max(sum, g.modelrbound);
  return std::isfinite(*r);
}

// mjr_render's own test (render_gl3.c, MuJoCo 2.2.2) of a plane seen from behind, in its float
// arithmetic: such planes, and geoms with alpha < 0.995, are drawn transparent (no depth write).
float FacingPlane(const float* head, const mjvGeom& g) {
  return (head[0] - g.pos[0]) * g.mat[2] + (head[1] - g.pos[1]) * g.mat[5] +
         (head[2] - g.pos[2]) * g.mat[8];
}

}  // namespace

bool Renderer::Select(const PinholeView& v, bool depth_only) {
  const Eigen::Vector3d right_d = v.R_world_cam.col(0), down_d = v.R_world_cam.col(1),
                        fwd_d = v.R_world_cam.col(2);
  const Eigen::Vector3f right = right_d.cast<float>(), down = down_d.cast<float>(),
                        fwd = fwd_d.cast<float>();
  const float head[3] = {static_cast<float>(v.p_world[0]), static_cast<float>(v.p_world[1]),
                         static_cast<float>(v.p_world[2])};
  // The frustum's side planes through the eye: x >= u0 z, x <= u1 z, y >= v0 z, y <= v1 z.
  const auto norm = [](double t) { return static_cast<float>(std::sqrt(1.0 + t * t)); };
  const float u0 = static_cast<float>(v.u0), u1 = static_cast<float>(v.u1);
  const float v0 = static_cast<float>(v.v0), v1 = static_cast<float>(v.v1);
  const float nu0 = norm(v.u0), nu1 = norm(v.u1), nv0 = norm(v.v0), nv1 = norm(v.v1);
  const float znear = static_cast<float>(v.znear), zfar = static_cast<float>(v.zfar);
  const auto outside = [&](const mjvGeom& g) {
    float r = 0;
    if (!BoundingRadius(g, &r)) return false;
    r = 1.01f * r + 1e-4f;  // float rounding of the frustum and the pose
    const Eigen::Vector3f d(g.pos[0] - head[0], g.pos[1] - head[1], g.pos[2] - head[2]);
    const float x = right.dot(d), y = down.dot(d), z = fwd.dot(d);
    return z < znear - r || z > zfar + r || x - u0 * z < -r * nu0 || u1 * z - x < -r * nu1 ||
           y - v0 * z < -r * nv0 || v1 * z - y < -r * nv1;
  };
  // Opaque planes go after the other opaque geoms; transparent geoms keep their places and
  // order (mjr_render sorts them by distance itself), so none is culled or moved.
  int n = 0;
  const int total = static_cast<int>(all_.size());
  for (int pass = 0; pass < 2; ++pass) {
    for (const mjvGeom& g : all_) {
      const bool transparent = g.rgba[3] < 0.995;
      const bool plane = g.type == mjGEOM_PLANE;
      float facing = 1.0f;
      if (plane) {
        facing = FacingPlane(head, g);
        // Near edge-on, mjr_render's call could go either way: leave it to the plain path.
        if (std::fabs(facing) < 1e-5f && depth_only) return false;
      }
      const bool opaque_plane = plane && !transparent && facing > 1e-5f;
      if ((pass == 1) != opaque_plane) continue;
      if (depth_only && (transparent || (plane && facing < 0))) continue;
      if (!transparent && !plane && outside(g)) continue;
      scn_.geoms[n++] = g;
    }
  }
  scn_.ngeom = n;
  skipped_ += total - n;
  return true;
}

void Renderer::Draw(const PinholeView& v, int frame_height) {
  if (lean_) (void)Select(v, /*depth_only=*/false);
  Render(v, frame_height);
}

void Renderer::DrawDepth(const PinholeView& v, int frame_height) {
  if (!unlit_depth_ || !Select(v, /*depth_only=*/true)) return Draw(v, frame_height);
  scn_.flags[mjRND_SEGMENT] = 1;
  Render(v, frame_height);
  scn_.flags[mjRND_SEGMENT] = 0;
}

void Renderer::Render(const PinholeView& v, int frame_height) {
  drawn_ += scn_.ngeom;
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
  if (lean_) all_.assign(scn_.geoms, scn_.geoms + scn_.ngeom);
  drawn_ += scn_.ngeom;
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
