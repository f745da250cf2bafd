#include "gui/keyboard_teleop.h"

namespace glissade {
namespace {

double axis(const Uint8* keys, SDL_Scancode negative, SDL_Scancode positive) {
  return (keys[positive] ? 1.0 : 0.0) - (keys[negative] ? 1.0 : 0.0);
}

}  // namespace

GamepadState keyboardPadState(const Uint8* keys) {
  GamepadState s;
  s.connected = true;
  auto set = [&s](PadAxis a, double v) { s.axes[static_cast<int>(a)] = v; };
  auto press = [&s](PadButton b, bool v) { s.buttons[static_cast<int>(b)] = v; };
  // SDL's stick y points down: forward (W) is -1
  set(PadAxis::kLeftX, axis(keys, SDL_SCANCODE_A, SDL_SCANCODE_D));
  set(PadAxis::kLeftY, axis(keys, SDL_SCANCODE_W, SDL_SCANCODE_S));
  set(PadAxis::kRightTrigger, keys[SDL_SCANCODE_E] ? 1.0 : 0.0);
  set(PadAxis::kLeftTrigger, keys[SDL_SCANCODE_Q] ? 1.0 : 0.0);
  set(PadAxis::kRightX, axis(keys, SDL_SCANCODE_J, SDL_SCANCODE_L));
  set(PadAxis::kRightY, axis(keys, SDL_SCANCODE_I, SDL_SCANCODE_K));
  press(PadButton::kRightShoulder, keys[SDL_SCANCODE_U]);
  press(PadButton::kLeftShoulder, keys[SDL_SCANCODE_O]);
  press(PadButton::kY, keys[SDL_SCANCODE_TAB]);
  press(PadButton::kX, keys[SDL_SCANCODE_M]);
  press(PadButton::kBack, keys[SDL_SCANCODE_BACKSPACE]);
  press(PadButton::kStart, keys[SDL_SCANCODE_P]);
  press(PadButton::kDpadDown, keys[SDL_SCANCODE_MINUS]);
  press(PadButton::kDpadUp, keys[SDL_SCANCODE_EQUALS]);
  return s;
}

}  // namespace glissade
