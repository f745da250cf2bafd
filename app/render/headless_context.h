// An OpenGL 3.3 core context with no window, for `glissade render` and `run --render-every`.
// One small interface, so that an EGL surfaceless backend can replace OSMesa (which Mesa
// dropped in 25.1) without touching the renderer.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace glissade {

// A current GL 3.3 core context drawing into an off-screen, 4x multisampled framebuffer of a
// fixed size. The GL functions are loaded (glad) when it is created.
class HeadlessContext {
 public:
  virtual ~HeadlessContext() = default;

  // Size of the framebuffer [px].
  virtual int width() const = 0;
  virtual int height() const = 0;
  // Which implementation this is ("osmesa").
  virtual std::string backendName() const = 0;
  // Binds the off-screen framebuffer as the draw target: call before drawing a frame.
  virtual void beginFrame() = 0;
  // Resolves the frame and reads it back as RGBA8, top row first (width * height * 4 bytes).
  virtual void readPixels(std::vector<std::uint8_t>* rgba) = 0;
};

// Creates the headless context (OSMesa). Throws std::runtime_error naming what failed.
std::unique_ptr<HeadlessContext> createHeadlessContext(int width, int height);

}  // namespace glissade
