#include "sim/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <stdexcept>
#include <string>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace seekbench::sim {
namespace {

#if defined(__SANITIZE_ADDRESS__)
// Under the asan preset: Mesa's EGL driver keeps a few hundred bytes from display set-up to
// exit and is unloaded before LeakSanitizer looks, so no suppression (cmake/lsan.supp) can name
// it. What EGL allocates while a display is set up or torn down is not leak-checked.
using EglAllocations = __lsan::ScopedDisabler;
#else
struct EglAllocations {};
#endif

// The backend's library is opened at run time, RTLD_GLOBAL, and only the chosen one: MuJoCo's
// GL loader looks up eglGetProcAddress / OSMesaGetProcAddress among the loaded symbols once
// per process, so a process that had both loaded would resolve GL through the wrong one.
GlBackend* LoadedBackend() {
  static GlBackend backend;
  return &backend;
}

void* LoadBackendLibrary(GlBackend backend) {
  static void* handle = nullptr;
  if (handle) {
    if (*LoadedBackend() != backend) {
      throw std::runtime_error(std::string("render backend ") + GlBackendName(backend) +
                               " requested after " + GlBackendName(*LoadedBackend()) +
                               " in the same process; use one backend per process");
    }
    return handle;
  }
  const char* names[2] = {nullptr, nullptr};
  if (backend == GlBackend::kOsmesa) {
    names[0] = "libOSMesa.so.8";
    names[1] = "libOSMesa.so";
  } else {
    names[0] = "libEGL.so.1";
    names[1] = "libEGL.so";
  }
  for (const char* n : names) {
    handle = dlopen(n, RTLD_NOW | RTLD_GLOBAL);
    if (handle) break;
  }
  if (!handle) {
    throw std::runtime_error(std::string("render backend ") + GlBackendName(backend) +
                             ": cannot load " + names[0] + " (" + dlerror() + ")");
  }
  *LoadedBackend() = backend;
  return handle;
}

template <class F>
F Symbol(GlBackend backend, const char* name) {
  void* f = dlsym(LoadBackendLibrary(backend), name);
  if (!f) throw std::runtime_error(std::string("render backend: missing symbol ") + name);
  return reinterpret_cast<F>(f);
}

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext(int width, int height) : width_(width), height_(height) {
    create_ = Symbol<decltype(&OSMesaCreateContextExt)>(kB, "OSMesaCreateContextExt");
    destroy_ = Symbol<decltype(&OSMesaDestroyContext)>(kB, "OSMesaDestroyContext");
    make_current_ = Symbol<decltype(&OSMesaMakeCurrent)>(kB, "OSMesaMakeCurrent");
    ctx_ = create_(OSMESA_RGBA, 24, 8, 8, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa: could not create a context");
    buffer_.resize(static_cast<std::size_t>(width) * height * 4);
    MakeCurrent();
  }
  ~OsmesaContext() override { destroy_(ctx_); }
  void MakeCurrent() override {
    if (!make_current_(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw std::runtime_error("OSMesa: could not make the context current");
    }
  }

 private:
  static constexpr GlBackend kB = GlBackend::kOsmesa;
  decltype(&OSMesaCreateContextExt) create_;
  decltype(&OSMesaDestroyContext) destroy_;
  decltype(&OSMesaMakeCurrent) make_current_;
  OSMesaContext ctx_{nullptr};
  int width_, height_;
  std::vector<unsigned char> buffer_;
};

class EglContext final : public GlContext {
 public:
  EglContext() {
#define SEEKBENCH_EGL(name) name##_ = Symbol<decltype(&::name)>(kB, #name)
    SEEKBENCH_EGL(eglGetProcAddress);
    SEEKBENCH_EGL(eglGetDisplay);
    SEEKBENCH_EGL(eglInitialize);
    SEEKBENCH_EGL(eglChooseConfig);
    SEEKBENCH_EGL(eglBindAPI);
    SEEKBENCH_EGL(eglCreateContext);
    SEEKBENCH_EGL(eglMakeCurrent);
    SEEKBENCH_EGL(eglDestroyContext);
    SEEKBENCH_EGL(eglTerminate);
#undef SEEKBENCH_EGL
    const EglAllocations egl_allocations;
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress_("eglGetPlatformDisplayEXT"));
    if (get_display)
      display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) display_ = eglGetDisplay_(EGL_DEFAULT_DISPLAY);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !eglInitialize_(display_, &major, &minor)) {
      throw std::runtime_error("EGL: no display could be initialized");
    }
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,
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
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_NONE};
    EGLConfig config;
    EGLint n = 0;
    if (!eglChooseConfig_(display_, config_attribs, &config, 1, &n) || n < 1) {
      // Surfaceless displays may expose configs without pbuffer support.
      const EGLint any[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      if (!eglChooseConfig_(display_, any, &config, 1, &n) || n < 1) {
        throw std::runtime_error("EGL: no OpenGL-capable config");
      }
    }
    if (!eglBindAPI_(EGL_OPENGL_API)) throw std::runtime_error("EGL: cannot bind the OpenGL API");
    ctx_ = eglCreateContext_(display_, config, EGL_NO_CONTEXT, nullptr);
    if (ctx_ == EGL_NO_CONTEXT) throw std::runtime_error("EGL: could not create a context");
    MakeCurrent();
  }
  ~EglContext() override {
    const EglAllocations egl_allocations;
    eglMakeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext_(display_, ctx_);
    eglTerminate_(display_);
  }
  void MakeCurrent() override {
    if (!eglMakeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_)) {
      throw std::runtime_error("EGL: could not make the context current (surfaceless)");
    }
  }

 private:
  static constexpr GlBackend kB = GlBackend::kEgl;
  decltype(&::eglGetProcAddress) eglGetProcAddress_;
  decltype(&::eglGetDisplay) eglGetDisplay_;
  decltype(&::eglInitialize) eglInitialize_;
  decltype(&::eglChooseConfig) eglChooseConfig_;
  decltype(&::eglBindAPI) eglBindAPI_;
  decltype(&::eglCreateContext) eglCreateContext_;
  decltype(&::eglMakeCurrent) eglMakeCurrent_;
  decltype(&::eglDestroyContext) eglDestroyContext_;
  decltype(&::eglTerminate) eglTerminate_;
  EGLDisplay display_{EGL_NO_DISPLAY};
  EGLContext ctx_{EGL_NO_CONTEXT};
};

}  // namespace

GlBackend ParseGlBackend(const std::string& name) {
  if (name == "osmesa") return GlBackend::kOsmesa;
  if (name == "egl") return GlBackend::kEgl;
  throw std::invalid_argument("unknown render backend '" + name + "' (expected osmesa or egl)");
}

const char* GlBackendName(GlBackend b) { return b == GlBackend::kOsmesa ? "osmesa" : "egl"; }

std::unique_ptr<GlContext> GlContext::Create(GlBackend backend, int width, int height) {
  if (backend == GlBackend::kOsmesa) return std::make_unique<OsmesaContext>(width, height);
  return std::make_unique<EglContext>();
}

}  // namespace seekbench::sim
