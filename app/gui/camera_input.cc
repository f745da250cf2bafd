#include "gui/camera_input.h"

#include <algorithm>
#include <cmath>

namespace glissade {

void applyCameraInput(const SDL_Event& event, double view_height, OrbitCamera* camera) {
  constexpr double kRadiansPerPixel = 0.008;
  if (event.type == SDL_MOUSEMOTION) {
    if (event.motion.state & SDL_BUTTON_LMASK) {
      camera->orbit(-kRadiansPerPixel * event.motion.xrel, kRadiansPerPixel * event.motion.yrel);
    } else if (event.motion.state & (SDL_BUTTON_RMASK | SDL_BUTTON_MMASK)) {
      // the target follows the pointer: one view height of drag is one camera distance
      const double h = std::max(1.0, view_height);
      camera->pan(-event.motion.xrel / h, event.motion.yrel / h);
    }
  } else if (event.type == SDL_MOUSEWHEEL) {
    camera->zoom(std::pow(0.9, event.wheel.y));
  }
}

}  // namespace glissade
