// OSMesa behind GlDriverContext: Mesa's software rasteriser into client memory. This file does
// not include glad: Mesa 25's <GL/osmesa.h> must come with Mesa's own <GL/gl.h>.
//
// libOSMesa is opened with dlopen the first time a context is asked for, not linked: it pulls in
// LLVM (about 60 MB of relocations, 0.07 s at every start of every glissade process), and it is
// only the fallback where EGL cannot start.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <string>
#include <type_traits>
#include <vector>

#include "render/gl_driver_context.h"
#include "render/headless_context.h"

namespace glissade {
namespace {

// The OSMesa functions glissade calls, from the library opened at run time
struct OsmesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
  std::string error;  // why it could not be loaded ("" when it was)
};

const OsmesaApi& osmesaApi() {
  static const OsmesaApi api = [] {
    OsmesaApi a;
    void* library = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
      library = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (library != nullptr) break;
    }
    if (library == nullptr) {
      const char* error = dlerror();
      a.error = std::string("OSMesa could not be loaded (libOSMesa.so.8: ") + (error ? error : "not found") + ")";
      return a;
    }
    auto load = [&](auto* slot, const char* symbol) {
      *slot = reinterpret_cast<std::remove_pointer_t<decltype(slot)>>(dlsym(library, symbol));
      if (*slot == nullptr && a.error.empty()) a.error = std::string("libOSMesa has no ") + symbol;
    };
    load(&a.create_context_attribs, "OSMesaCreateContextAttribs");
    load(&a.make_current, "OSMesaMakeCurrent");
    load(&a.destroy_context, "OSMesaDestroyContext");
    load(&a.get_proc_address, "OSMesaGetProcAddress");
    return a;  // the library stays open for the process's life
  }();
  return api;
}

class OsmesaDriverContext final : public GlDriverContext {
 public:
  OsmesaDriverContext(OSMesaContext context, std::vector<unsigned char> buffer)
      : context_(context), buffer_(std::move(buffer)) {}
  ~OsmesaDriverContext() override { osmesaApi().destroy_context(context_); }
  std::string name() const override { return "osmesa"; }
  GlProcLoader procLoader() const override {
    return reinterpret_cast<GlProcLoader>(osmesaApi().get_proc_address);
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
  const OsmesaApi& api = osmesaApi();
  if (!api.error.empty()) {
    *why_not = api.error;
    return nullptr;
  }
  OSMesaContext context = api.create_context_attribs(attribs, nullptr);
  if (context == nullptr) {
    *why_not = "OSMesa could not create an OpenGL 3.3 core context";
    return nullptr;
  }
  std::vector<unsigned char> buffer(static_cast<std::size_t>(width) * height * 4);
  if (!api.make_current(context, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    api.destroy_context(context);
    *why_not = "OSMesa could not make its context current";
    return nullptr;
  }
  return std::make_unique<OsmesaDriverContext>(context, std::move(buffer));
}

}  // namespace glissade
