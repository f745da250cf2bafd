// The window-system side of a headless OpenGL context: one small interface per API that can make
// a GL 3.3 core context current with no window (EGL, OSMesa). Private to app/render: callers use
// HeadlessContext, which draws into its own framebuffer whichever driver made the context.
#pragma once

#include <memory>
#include <string>

namespace glissade {

// The signature of glad's GLADloadfunc, spelled out so that a driver's file need not include
// glad (OSMesa's header does not compile after glad's on Mesa 25).
using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);

// A current OpenGL 3.3 core context. Destroying it releases the context.
class GlDriverContext {
 public:
  virtual ~GlDriverContext() = default;
  // "egl-device", "egl-surfaceless" or "osmesa".
  virtual std::string name() const = 0;
  // Resolves GL functions for this context.
  virtual GlProcLoader procLoader() const = 0;
};

// EGL without a window: a GPU's device display (EGL_EXT_platform_device) where one is present,
// otherwise Mesa's surfaceless platform (EGL_MESA_platform_surfaceless; llvmpipe with no GPU).
// libEGL is loaded at run time. Returns null and sets *why_not when EGL cannot start.
std::unique_ptr<GlDriverContext> createEglDriverContext(std::string* why_not);

// Mesa's OSMesa (removed in Mesa 25.1), drawing into client memory of the given size. Returns
// null and sets *why_not when it cannot start or was not built in.
std::unique_ptr<GlDriverContext> createOsmesaDriverContext(int width, int height,
                                                           std::string* why_not);

}  // namespace glissade
