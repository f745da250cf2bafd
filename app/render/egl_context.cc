// EGL behind GlDriverContext, with no window and no surface: an OpenGL 3.3 core context made
// current with EGL_NO_SURFACE (EGL_KHR_surfaceless_context), drawing only into framebuffer
// objects. The display is, in this order: a GPU's EGL device (EGL_EXT_platform_device, the way
// to a GPU with no display server, NVIDIA's included), Mesa's surfaceless platform
// (EGL_MESA_platform_surfaceless: a render node if there is one, llvmpipe otherwise), then a
// software EGL device. libEGL.so.1 is opened at run time by glad's EGL loader.
#include <glad/egl.h>

#include <string>
#include <vector>

#include "render/gl_driver_context.h"

namespace glissade {
namespace {

class EglDriverContext final : public GlDriverContext {
 public:
  EglDriverContext(EGLDisplay display, EGLContext context, std::string name)
      : display_(display), context_(context), name_(std::move(name)) {}
  ~EglDriverContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  std::string name() const override { return name_; }
  GlProcLoader procLoader() const override {
    return reinterpret_cast<GlProcLoader>(eglGetProcAddress);
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
  std::string name_;
};

std::string eglErrorName(EGLint error) {
  switch (error) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(error);
  }
}

bool hasExtension(const char* list, const std::string& name) {
  if (list == nullptr) return false;
  const std::string all = std::string(" ") + list + " ";
  return all.find(" " + name + " ") != std::string::npos;
}

// A display to try: how to open it, and what to call it.
struct Candidate {
  EGLenum platform;
  void* native;
  std::string name;
};

std::vector<Candidate> candidates() {
  std::vector<Candidate> result, software;
  if (GLAD_EGL_EXT_device_enumeration && GLAD_EGL_EXT_platform_device && eglQueryDevicesEXT) {
    EGLint count = 0;
    if (eglQueryDevicesEXT(0, nullptr, &count) && count > 0) {
      std::vector<EGLDeviceEXT> devices(count);
      eglQueryDevicesEXT(count, devices.data(), &count);
      for (EGLint i = 0; i < count; ++i) {
        const char* extensions =
            eglQueryDeviceStringEXT ? eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS) : nullptr;
        Candidate c{EGL_PLATFORM_DEVICE_EXT, devices[i], "egl-device"};
        (hasExtension(extensions, "EGL_MESA_device_software") ? software : result).push_back(c);
      }
    }
  }
  if (GLAD_EGL_MESA_platform_surfaceless) {
    result.push_back({EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, "egl-surfaceless"});
  }
  result.insert(result.end(), software.begin(), software.end());
  return result;
}

// An OpenGL 3.3 core context on the display, current with no surface; or null and *why_not.
EGLContext makeContext(EGLDisplay display, std::string* why_not) {
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    *why_not = "eglInitialize: " + eglErrorName(eglGetError());
    return EGL_NO_CONTEXT;
  }
  // the display's version and extensions load the rest of EGL (1.5, surfaceless contexts)
  if (gladLoaderLoadEGL(display) == 0) {
    *why_not = "could not load EGL's functions for the display";
    eglTerminate(display);
    return EGL_NO_CONTEXT;
  }
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
    *why_not = "the display has no EGL_KHR_surfaceless_context";
    eglTerminate(display);
    return EGL_NO_CONTEXT;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    *why_not = "eglBindAPI(EGL_OPENGL_API): " + eglErrorName(eglGetError());
    eglTerminate(display);
    return EGL_NO_CONTEXT;
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint found = 0;
    if (!eglChooseConfig(display, wanted, &config, 1, &found) || found < 1) {
      *why_not = "no EGL config renders OpenGL";
      eglTerminate(display);
      return EGL_NO_CONTEXT;
    }
  }
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) {
    *why_not = "eglCreateContext (OpenGL 3.3 core): " + eglErrorName(eglGetError());
    eglTerminate(display);
    return EGL_NO_CONTEXT;
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    *why_not = "eglMakeCurrent without a surface: " + eglErrorName(eglGetError());
    eglDestroyContext(display, context);
    eglTerminate(display);
    return EGL_NO_CONTEXT;
  }
  return context;
}

}  // namespace

std::unique_ptr<GlDriverContext> createEglDriverContext(std::string* why_not) {
  // with no display yet, glad loads EGL 1.4 and the client extensions (platforms, devices)
  if (gladLoaderLoadEGL(EGL_NO_DISPLAY) == 0) {
    *why_not = "libEGL.so.1 could not be loaded (Debian: libegl1 and libegl-mesa0)";
    return nullptr;
  }
  if (!GLAD_EGL_EXT_platform_base || eglGetPlatformDisplayEXT == nullptr) {
    *why_not = "libEGL has no EGL_EXT_platform_base, so no display without a window system";
    return nullptr;
  }
  std::string reasons;
  for (const Candidate& c : candidates()) {
    EGLDisplay display = eglGetPlatformDisplayEXT(c.platform, c.native, nullptr);
    std::string why;
    if (display == EGL_NO_DISPLAY) {
      why = "eglGetPlatformDisplay: " + eglErrorName(eglGetError());
    } else if (EGLContext context = makeContext(display, &why); context != EGL_NO_CONTEXT) {
      return std::make_unique<EglDriverContext>(display, context, c.name);
    }
    reasons += (reasons.empty() ? "" : "; ") + c.name + ": " + why;
  }
  *why_not = reasons.empty() ? "libEGL offers neither EGL_EXT_platform_device nor "
                               "EGL_MESA_platform_surfaceless"
                             : reasons;
  return nullptr;
}

}  // namespace glissade
