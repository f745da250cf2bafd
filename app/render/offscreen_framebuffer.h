// A multisampled off-screen framebuffer that resolves into a plain one for reading back.
#pragma once

#include <cstdint>
#include <vector>

#include <glad/gl.h>

namespace glissade {

// Colour and depth-stencil renderbuffers, 4x multisampled, plus a single-sample resolve target.
// Needs a current GL 3.3 context for its whole life.
class OffscreenFramebuffer {
 public:
  // Throws std::runtime_error if the framebuffer is incomplete.
  OffscreenFramebuffer(int width, int height, int samples);
  ~OffscreenFramebuffer();
  OffscreenFramebuffer(const OffscreenFramebuffer&) = delete;
  OffscreenFramebuffer& operator=(const OffscreenFramebuffer&) = delete;

  // Binds the multisampled framebuffer for drawing.
  void bind() const;
  // Resolves and reads RGBA8, top row first.
  void read(std::vector<std::uint8_t>* rgba) const;

 private:
  int width_, height_;
  GLuint fbo_ = 0, colour_ = 0, depth_ = 0;
  GLuint resolve_fbo_ = 0, resolve_colour_ = 0;
};

// Reads the currently bound read framebuffer's colour as RGBA8, top row first.
void readFramebuffer(int width, int height, std::vector<std::uint8_t>* rgba);

}  // namespace glissade
