#include "render/headless_context.h"

#include <stdexcept>
#include <string>

namespace glissade {

// Backends (one file each).
std::unique_ptr<HeadlessContext> createOsmesaContext(int width, int height);

std::unique_ptr<HeadlessContext> createHeadlessContext(int width, int height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw std::runtime_error("headless context: " + std::to_string(width) + "x" +
                             std::to_string(height) + ": expected a size within 16..8192 px");
  }
  return createOsmesaContext(width, height);
}

}  // namespace glissade
