#pragma once
// Headless OpenGL contexts for MuJoCo's renderer: OSMesa (software, runs anywhere) or EGL
// surfaceless (Mesa or a GPU driver). The libraries are loaded at run time, so the CLI starts on
// machines without them and says what is missing only when rendering is asked for.
//
// MuJoCo 2.2.2 resolves GL entry points through whichever loader it finds in the process, EGL
// first: once libEGL is loaded, OSMesa contexts no longer work. One process therefore uses one
// backend; asking for the other afterwards is an error, never a silent switch.

#include <string>
#include <thread>

namespace omniumi::sim {

enum class GlBackend { kOsmesa, kEgl };

// "osmesa" | "egl"; anything else -> core::UserError listing both.
GlBackend ParseGlBackend(const std::string& name);
const char* GlBackendName(GlBackend backend);

// A context owned by the thread that created it (one per worker thread). Construction makes it
// current; it fails with core::UserError naming the backend and the cause.
class GlContext {
 public:
  explicit GlContext(GlBackend backend);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current on the calling thread, which must be the owner.
  void MakeCurrent();
  [[nodiscard]] GlBackend backend() const { return backend_; }
  [[nodiscard]] std::thread::id owner() const { return owner_; }
  // e.g. "4.5 (Compatibility Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)"
  [[nodiscard]] const std::string& description() const { return description_; }

 private:
  GlBackend backend_;
  std::thread::id owner_;
  std::string description_;
  void* context_ = nullptr;
  void* display_ = nullptr;            // EGL
  unsigned char buffer_[4 * 4 * 4]{};  // OSMesa default framebuffer (MuJoCo renders to an FBO)
};

}  // namespace omniumi::sim
