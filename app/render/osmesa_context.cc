// OSMesa behind GlDriverContext: Mesa's software rasteriser into client memory. This file does
// not include glad: Mesa 25's <GL/osmesa.h> must come with Mesa's own <GL/gl.h>.
#include <GL/osmesa.h>

#include <vector>

#include "render/gl_driver_context.h"
#include "render/headless_context.h"

namespace glissade {
namespace {

class OsmesaDriverContext final : public GlDriverContext {
 public:
  OsmesaDriverContext(OSMesaContext context, std::vector<unsigned char> buffer)
      : context_(context), buffer_(std::move(buffer)) {}
  ~OsmesaDriverContext() override { OSMesaDestroyContext(context_); }
  std::string name() const override { return "osmesa"; }
  GlProcLoader procLoader() const override {
    return reinterpret_cast<GlProcLoader>(&OSMesaGetProcAddress);
  }

 private:
  OSMesaContext context_;
  std::vector<unsigned char> buffer_;  // OSMesa's own colour buffer (frames go to an FBO)
};

}  // namespace

bool osmesaBuiltIn() { return true; }

std::unique_ptr<GlDriverContext> createOsmesaDriverContext(int width, int height,
                                                           std::string* why_not) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                         OSMESA_DEPTH_BITS, 24,
                         OSMESA_STENCIL_BITS, 8,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3,
                         0};
  OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (context == nullptr) {
    *why_not = "OSMesa could not create an OpenGL 3.3 core context";
    return nullptr;
  }
  std::vector<unsigned char> buffer(static_cast<std::size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context);
    *why_not = "OSMesa could not make its context current";
    return nullptr;
  }
  return std::make_unique<OsmesaDriverContext>(context, std::move(buffer));
}

}  // namespace glissade
