#include "study_gui/back_buffer_png.h"

#include <cstdint>
#include <vector>

#include <glad/gl.h>

#include "render/offscreen_framebuffer.h"
#include "render/png_writer.h"

namespace glissade {

void writeBackBufferPng(const std::string& path, int width, int height) {
  glFinish();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  std::vector<std::uint8_t> rgba;
  readFramebuffer(width, height, &rgba);
  writePng(path, width, height, rgba);
}

}  // namespace glissade
