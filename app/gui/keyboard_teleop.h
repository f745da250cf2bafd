// The keyboard as a stand-in game controller, when no pad is connected. It fills a
// GamepadState, so the same mapping, dead zone and speed limits apply:
//   W/S forward/back, A/D left/right, E/Q up/down               (left stick, triggers)
//   I/K and J/L tilt, U/O turn about the vertical                 (right stick, shoulders)
//   Tab translation/rotation/both, M next mode, Backspace reset, P pause, -/= slower/faster
#pragma once

#include <SDL.h>

#include "input/gamepad_state.h"

namespace glissade {

// The pad state the held keys stand for (connected).
GamepadState keyboardPadState(const Uint8* keys);

}  // namespace glissade
