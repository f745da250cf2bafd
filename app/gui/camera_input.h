// The mouse on the 3-D view: left drag orbits, right or middle drag pans, the wheel zooms.
#pragma once

#include <SDL.h>

#include "render/camera.h"

namespace glissade {

// Moves `camera` by a mouse event over a view `view_height` pixels tall; other events are
// ignored. The caller leaves out events the panel has taken.
void applyCameraInput(const SDL_Event& event, double view_height, OrbitCamera* camera);

}  // namespace glissade
