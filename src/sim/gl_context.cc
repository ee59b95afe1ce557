#include "sim/gl_context.h"

#include <dlfcn.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include "core/status.h"

namespace omniumi::sim {
namespace {

using core::UserError;

// OSMesa entry points.
using OSMesaCreateContextExtFn = OSMesaContext (*)(GLenum, GLint, GLint, GLint, OSMesaContext);
using OSMesaMakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using OSMesaDestroyContextFn = void (*)(OSMesaContext);
// EGL entry points.
using eglGetProcAddressFn = void (*(*)(const char*))();
using eglInitializeFn = EGLBoolean (*)(EGLDisplay, EGLint*, EGLint*);
using eglChooseConfigFn = EGLBoolean (*)(EGLDisplay, const EGLint*, EGLConfig*, EGLint, EGLint*);
using eglBindAPIFn = EGLBoolean (*)(EGLenum);
using eglCreateContextFn = EGLContext (*)(EGLDisplay, EGLConfig, EGLContext, const EGLint*);
using eglMakeCurrentFn = EGLBoolean (*)(EGLDisplay, EGLSurface, EGLSurface, EGLContext);
using eglDestroyContextFn = EGLBoolean (*)(EGLDisplay, EGLContext);
using eglGetErrorFn = EGLint (*)();
using eglQueryStringFn = const char* (*)(EGLDisplay, EGLint);
using eglTerminateFn = EGLBoolean (*)(EGLDisplay);
using eglReleaseThreadFn = EGLBoolean (*)();
// GL, resolved through the backend.
using glGetStringFn = const GLubyte* (*)(GLenum);

struct Api {
  void* lib = nullptr;
  OSMesaCreateContextExtFn osmesa_create = nullptr;
  OSMesaMakeCurrentFn osmesa_make_current = nullptr;
  OSMesaDestroyContextFn osmesa_destroy = nullptr;
  eglGetProcAddressFn egl_proc = nullptr;
  eglInitializeFn egl_initialize = nullptr;
  eglChooseConfigFn egl_choose_config = nullptr;
  eglBindAPIFn egl_bind_api = nullptr;
  eglCreateContextFn egl_create = nullptr;
  eglMakeCurrentFn egl_make_current = nullptr;
  eglDestroyContextFn egl_destroy = nullptr;
  eglGetErrorFn egl_error = nullptr;
  eglQueryStringFn egl_query = nullptr;
  eglTerminateFn egl_terminate = nullptr;
  eglReleaseThreadFn egl_release_thread = nullptr;
  glGetStringFn gl_get_string = nullptr;
};

std::mutex g_mutex;
int g_process_backend = -1;   // the backend this process bound (see the header)
int g_live_egl_contexts = 0;  // the EGL display is terminated when the last context goes
Api g_api;

std::string LibraryFor(GlBackend b) {
  const char* env =
      std::getenv(b == GlBackend::kOsmesa ? "OMNIUMI_OSMESA_LIBRARY" : "OMNIUMI_EGL_LIBRARY");
  if (env != nullptr && *env != '\0') return env;
  return b == GlBackend::kOsmesa ? "libOSMesa.so.8" : "libEGL.so.1";
}

template <typename Fn>
Fn Sym(void* lib, const char* name, const std::string& what) {
  void* p = dlsym(lib, name);
  if (p == nullptr) throw UserError(what + ": " + name + " not found in the library");
  return reinterpret_cast<Fn>(p);
}

// Loads the backend's library once per process (RTLD_GLOBAL, so MuJoCo's loader finds it).
const Api& LoadApi(GlBackend b) {
  const std::string name = GlBackendName(b);
  if (g_process_backend >= 0 && g_process_backend != static_cast<int>(b)) {
    throw UserError(std::string("--gl ") + name + ": this process already rendered with " +
                    GlBackendName(static_cast<GlBackend>(g_process_backend)) +
                    "; MuJoCo binds one GL backend per process");
  }
  if (g_api.lib != nullptr) return g_api;
  const std::string lib = LibraryFor(b);
  const std::string what = "--gl " + name + " unavailable (" + lib + ")";
  void* h = dlopen(lib.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (h == nullptr) {
    const char* err = dlerror();
    throw UserError(what + ": " + (err != nullptr ? err : "cannot load") +
                    (b == GlBackend::kOsmesa
                         ? "; run scripts/install-deps (libosmesa6)"
                         : "; run scripts/install-deps (libegl1, libegl-mesa0)"));
  }
  Api api;
  api.lib = h;
  if (b == GlBackend::kOsmesa) {
    api.osmesa_create = Sym<OSMesaCreateContextExtFn>(h, "OSMesaCreateContextExt", what);
    api.osmesa_make_current = Sym<OSMesaMakeCurrentFn>(h, "OSMesaMakeCurrent", what);
    api.osmesa_destroy = Sym<OSMesaDestroyContextFn>(h, "OSMesaDestroyContext", what);
    using GetProc = void* (*)(const char*);
    auto get_proc = Sym<GetProc>(h, "OSMesaGetProcAddress", what);
    api.gl_get_string = reinterpret_cast<glGetStringFn>(get_proc("glGetString"));
  } else {
    api.egl_proc = Sym<eglGetProcAddressFn>(h, "eglGetProcAddress", what);
    api.egl_initialize = Sym<eglInitializeFn>(h, "eglInitialize", what);
    api.egl_choose_config = Sym<eglChooseConfigFn>(h, "eglChooseConfig", what);
    api.egl_bind_api = Sym<eglBindAPIFn>(h, "eglBindAPI", what);
    api.egl_create = Sym<eglCreateContextFn>(h, "eglCreateContext", what);
    api.egl_make_current = Sym<eglMakeCurrentFn>(h, "eglMakeCurrent", what);
    api.egl_destroy = Sym<eglDestroyContextFn>(h, "eglDestroyContext", what);
    api.egl_error = Sym<eglGetErrorFn>(h, "eglGetError", what);
    api.egl_query = Sym<eglQueryStringFn>(h, "eglQueryString", what);
    api.egl_terminate = Sym<eglTerminateFn>(h, "eglTerminate", what);
    api.egl_release_thread = Sym<eglReleaseThreadFn>(h, "eglReleaseThread", what);
    api.gl_get_string = reinterpret_cast<glGetStringFn>(api.egl_proc("glGetString"));
  }
  g_api = api;
  g_process_backend = static_cast<int>(b);
  return g_api;
}

std::string Hex(EGLint v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(v));
  return buf;
}

}  // namespace

GlBackend ParseGlBackend(const std::string& name) {
  if (name == "osmesa") return GlBackend::kOsmesa;
  if (name == "egl") return GlBackend::kEgl;
  throw UserError("--gl: unknown backend '" + name + "' (expected osmesa or egl)");
}

const char* GlBackendName(GlBackend backend) {
  return backend == GlBackend::kOsmesa ? "osmesa" : "egl";
}

GlContext::GlContext(GlBackend backend) : backend_(backend), owner_(std::this_thread::get_id()) {
  std::lock_guard<std::mutex> lock(g_mutex);
  const Api& api = LoadApi(backend);
  const std::string what = std::string("--gl ") + GlBackendName(backend);
  if (backend == GlBackend::kOsmesa) {
    OSMesaContext ctx = api.osmesa_create(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (ctx == nullptr) throw UserError(what + ": OSMesaCreateContextExt failed");
    context_ = ctx;
    if (!api.osmesa_make_current(ctx, buffer_, GL_UNSIGNED_BYTE, 4, 4)) {
      api.osmesa_destroy(ctx);
      throw UserError(what + ": OSMesaMakeCurrent failed");
    }
  } else {
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(api.egl_proc("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr)
      throw UserError(what + ": EGL_EXT_platform_base is not supported");
    EGLDisplay dpy =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (dpy == EGL_NO_DISPLAY || !api.egl_initialize(dpy, &major, &minor))
      throw UserError(what + ": no surfaceless EGL display (eglInitialize error " +
                      Hex(api.egl_error()) + ")");
    display_ = dpy;
    // Failing after eglInitialize: leave the display as found (terminated unless in use).
    const auto fail = [&](const std::string& msg) {
      if (g_live_egl_contexts == 0) api.egl_terminate(dpy);
      throw UserError(what + ": " + msg);
    };
    const EGLint attribs[] = {EGL_SURFACE_TYPE,
                              EGL_PBUFFER_BIT,
                              EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_BIT,
                              EGL_RED_SIZE,
                              8,
                              EGL_GREEN_SIZE,
                              8,
                              EGL_BLUE_SIZE,
                              8,
                              EGL_ALPHA_SIZE,
                              8,
                              EGL_DEPTH_SIZE,
                              24,
                              EGL_STENCIL_SIZE,
                              8,
                              EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!api.egl_choose_config(dpy, attribs, &config, 1, &count) || count < 1)
      fail("no RGBA8/depth24 OpenGL config (error " + Hex(api.egl_error()) + ")");
    if (!api.egl_bind_api(EGL_OPENGL_API)) fail("desktop OpenGL is not available through EGL");
    EGLContext ctx = api.egl_create(dpy, config, EGL_NO_CONTEXT, nullptr);
    if (ctx == EGL_NO_CONTEXT) fail("eglCreateContext failed (error " + Hex(api.egl_error()) + ")");
    if (!api.egl_make_current(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
      const std::string err = Hex(api.egl_error());
      api.egl_destroy(dpy, ctx);
      fail("eglMakeCurrent without a surface failed (error " + err + ")");
    }
    context_ = ctx;
    ++g_live_egl_contexts;
  }
  if (api.gl_get_string != nullptr) {
    const auto* version = api.gl_get_string(GL_VERSION);
    const auto* renderer = api.gl_get_string(GL_RENDERER);
    if (version != nullptr) description_ = reinterpret_cast<const char*>(version);
    if (renderer != nullptr)
      description_ += std::string(", ") + reinterpret_cast<const char*>(renderer);
  }
}

GlContext::~GlContext() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (context_ == nullptr) return;
  if (backend_ == GlBackend::kOsmesa) {
    g_api.osmesa_make_current(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    g_api.osmesa_destroy(static_cast<OSMesaContext>(context_));
  } else {
    g_api.egl_make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    g_api.egl_destroy(display_, static_cast<EGLContext>(context_));
    g_api.egl_release_thread();
    // A GPU driver keeps worker threads per initialised display; terminating it when no context
    // is left lets them finish before the process exits (sanitizers scan live threads at exit).
    if (--g_live_egl_contexts == 0) g_api.egl_terminate(display_);
  }
}

void GlContext::MakeCurrent() {
  if (std::this_thread::get_id() != owner_)
    throw std::logic_error("GL context used from a thread that does not own it (one per thread)");
  std::lock_guard<std::mutex> lock(g_mutex);
  const bool ok = backend_ == GlBackend::kOsmesa
                      ? g_api.osmesa_make_current(static_cast<OSMesaContext>(context_), buffer_,
                                                  GL_UNSIGNED_BYTE, 4, 4) != 0
                      : g_api.egl_make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE,
                                               static_cast<EGLContext>(context_)) != 0;
  if (!ok) throw UserError(std::string("--gl ") + GlBackendName(backend_) + ": MakeCurrent failed");
}

}  // namespace omniumi::sim
