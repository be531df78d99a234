#pragma once
/// Head-less OpenGL contexts for MuJoCo's renderer: OSMesa (default, software) or EGL
/// (surfaceless Mesa llvmpipe or a GPU driver). Mesa 25 dropped OSMesa; EGL is the way on.

#include <memory>
#include <string>

namespace seekbench::sim {

enum class GlBackend { kOsmesa, kEgl };

/// "osmesa" | "egl". @throws std::invalid_argument otherwise.
GlBackend ParseGlBackend(const std::string& name);
const char* GlBackendName(GlBackend b);

class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Makes this context current on the calling thread.
  virtual void MakeCurrent() = 0;
  /// A context with a default framebuffer of at least width x height (MuJoCo renders into
  /// its own offscreen framebuffer). @throws std::runtime_error if the backend is unavailable.
  static std::unique_ptr<GlContext> Create(GlBackend backend, int width, int height);
};

}  // namespace seekbench::sim
