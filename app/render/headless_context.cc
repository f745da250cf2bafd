#include "render/headless_context.h"

#include <stdexcept>
#include <string>

#include "render/gl_driver_context.h"
#include "render/offscreen_framebuffer.h"

namespace glissade {

bool parseHeadlessGl(const std::string& text, HeadlessGl* gl) {
  if (text == "auto") *gl = HeadlessGl::kAuto;
  else if (text == "egl") *gl = HeadlessGl::kEgl;
  else if (text == "osmesa") *gl = HeadlessGl::kOsmesa;
  else return false;
  return true;
}

HeadlessContext::HeadlessContext(int width, int height, HeadlessGl gl)
    : width_(width), height_(height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw std::runtime_error("headless context: " + std::to_string(width) + "x" +
                             std::to_string(height) + ": expected a size within 16..8192 px");
  }
  std::string egl_why, osmesa_why;
  if (gl != HeadlessGl::kOsmesa) driver_ = createEglDriverContext(&egl_why);
  if (!driver_ && gl == HeadlessGl::kEgl) {
    throw std::runtime_error("headless OpenGL (--gl egl): EGL could not start: " + egl_why);
  }
  if (!driver_) {
    driver_ = createOsmesaDriverContext(width, height, &osmesa_why);
    if (!driver_) {
      throw std::runtime_error(
          gl == HeadlessGl::kOsmesa
              ? "headless OpenGL (--gl osmesa): " + osmesa_why
              : "headless OpenGL: EGL could not start (" + egl_why + "), nor OSMesa (" +
                    osmesa_why + "); install libegl1, libegl-mesa0 and libgl1-mesa-dri");
    }
    if (gl == HeadlessGl::kAuto) fallback_reason_ = egl_why;
  }
  backend_ = driver_->name();
  if (gladLoadGL(reinterpret_cast<GLADloadfunc>(driver_->procLoader())) == 0) {
    driver_.reset();
    throw std::runtime_error("headless OpenGL (" + backend_ +
                             "): could not load the OpenGL 3.3 core functions");
  }
  const GLubyte* renderer = glGetString(GL_RENDERER);
  renderer_ = renderer != nullptr ? reinterpret_cast<const char*>(renderer) : "?";
  framebuffer_ = std::make_unique<OffscreenFramebuffer>(width, height, 4);
}

HeadlessContext::~HeadlessContext() {
  framebuffer_.reset();  // GL objects go while the context is still current
  driver_.reset();
}

void HeadlessContext::beginFrame() { framebuffer_->bind(); }

void HeadlessContext::readPixels(std::vector<std::uint8_t>* rgba) {
  glFinish();
  framebuffer_->read(rgba);
}

std::unique_ptr<HeadlessContext> createHeadlessContext(int width, int height, HeadlessGl gl) {
  return std::make_unique<HeadlessContext>(width, height, gl);
}

}  // namespace glissade
