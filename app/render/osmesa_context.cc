// The OSMesa backend of HeadlessContext: Mesa's software rasteriser into client memory.
// glad's header comes first: it stands in for the <GL/gl.h> that osmesa.h includes
#include "render/offscreen_framebuffer.h"

#include <GL/osmesa.h>

#include <memory>
#include <stdexcept>

#include "render/headless_context.h"

namespace glissade {
namespace {

class OsmesaContext final : public HeadlessContext {
 public:
  OsmesaContext(int width, int height) : width_(width), height_(height) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr) {
      throw std::runtime_error("OSMesa: could not create an OpenGL 3.3 core context");
    }
    buffer_.resize(static_cast<std::size_t>(width) * height * 4);
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(context_);
      throw std::runtime_error("OSMesa: could not make the context current");
    }
    if (gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress)) == 0) {
      OSMesaDestroyContext(context_);
      throw std::runtime_error("OSMesa: could not load the OpenGL 3.3 functions");
    }
    framebuffer_ = std::make_unique<OffscreenFramebuffer>(width, height, 4);
  }

  ~OsmesaContext() override {
    framebuffer_.reset();  // GL objects go while the context is still current
    OSMesaDestroyContext(context_);
  }

  int width() const override { return width_; }
  int height() const override { return height_; }
  std::string backendName() const override { return "osmesa"; }
  void beginFrame() override { framebuffer_->bind(); }
  void readPixels(std::vector<std::uint8_t>* rgba) override {
    glFinish();
    framebuffer_->read(rgba);
  }

 private:
  int width_, height_;
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  std::unique_ptr<OffscreenFramebuffer> framebuffer_;
};

}  // namespace

std::unique_ptr<HeadlessContext> createOsmesaContext(int width, int height) {
  return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace glissade
