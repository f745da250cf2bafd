// An OpenGL 3.3 core context with no window, for `glissade render`, `run --render-every` and
// `bench --render`: EGL by default (a GPU's device, or Mesa's surfaceless platform), OSMesa as
// the fallback where it still exists (Mesa removed it in 25.1).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace glissade {

class GlDriverContext;
class OffscreenFramebuffer;

// Which API makes the context.
enum class HeadlessGl {
  kAuto,    // EGL, or OSMesa only if EGL cannot start
  kEgl,     // EGL only
  kOsmesa,  // OSMesa only
};

// "auto", "egl", "osmesa" to HeadlessGl; false if the text is none of them.
bool parseHeadlessGl(const std::string& text, HeadlessGl* gl);

// Whether this build has the OSMesa fallback (its Mesa still ships OSMesa).
bool osmesaBuiltIn();

// A current GL 3.3 core context drawing into an off-screen, 4x multisampled framebuffer of a
// fixed size; the GL functions are loaded (glad) when it is created. One at a time per process:
// the GL functions are process-wide.
class HeadlessContext {
 public:
  // Throws std::runtime_error naming why each API it tried could not start.
  HeadlessContext(int width, int height, HeadlessGl gl = HeadlessGl::kAuto);
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  // Size of the framebuffer [px].
  int width() const { return width_; }
  int height() const { return height_; }
  // Which API made the context: "egl-device", "egl-surfaceless" or "osmesa".
  const std::string& backendName() const { return backend_; }
  // The GL implementation that draws (GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  const std::string& renderer() const { return renderer_; }
  // With HeadlessGl::kAuto, why EGL could not start when OSMesa drew instead; empty otherwise.
  const std::string& fallbackReason() const { return fallback_reason_; }

  // Binds the off-screen framebuffer as the draw target: call before drawing a frame.
  void beginFrame();
  // Resolves the frame and reads it back as RGBA8, top row first (width * height * 4 bytes).
  void readPixels(std::vector<std::uint8_t>* rgba);

 private:
  int width_, height_;
  std::unique_ptr<GlDriverContext> driver_;
  std::unique_ptr<OffscreenFramebuffer> framebuffer_;
  std::string backend_, renderer_, fallback_reason_;
};

// Creates the headless context; throws std::runtime_error naming what failed.
std::unique_ptr<HeadlessContext> createHeadlessContext(int width, int height,
                                                       HeadlessGl gl = HeadlessGl::kAuto);

}  // namespace glissade
