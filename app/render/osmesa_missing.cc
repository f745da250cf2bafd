// Builds without OSMesa (Mesa 25.1 and later have none): the fallback says so.
#include "render/gl_driver_context.h"
#include "render/headless_context.h"

namespace glissade {

bool osmesaBuiltIn() { return false; }

std::unique_ptr<GlDriverContext> createOsmesaDriverContext(int, int, std::string* why_not) {
  *why_not = "this glissade was built without OSMesa (its Mesa has none; libosmesa6-dev)";
  return nullptr;
}

}  // namespace glissade
