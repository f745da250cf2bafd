// The state of a game controller and of a 6-axis joystick, as plain structs without SDL.
// The GUI translates SDL's controller state into these; everything after that is testable here.
#pragma once

#include <array>
#include <string>

namespace glissade {

// The axes of a game controller, in the order of SDL_GameControllerAxis.
enum class PadAxis { kLeftX, kLeftY, kRightX, kRightY, kLeftTrigger, kRightTrigger, kCount };

// The buttons of a game controller, in the order of SDL_GameControllerButton (SDL 2.26).
enum class PadButton {
  kA, kB, kX, kY, kBack, kGuide, kStart, kLeftStick, kRightStick, kLeftShoulder,
  kRightShoulder, kDpadUp, kDpadDown, kDpadLeft, kDpadRight, kMisc1, kPaddle1, kPaddle2,
  kPaddle3, kPaddle4, kTouchpad, kCount
};

// The number of game controller axes (SDL_CONTROLLER_AXIS_MAX).
inline constexpr int kPadAxisCount = static_cast<int>(PadAxis::kCount);
// The number of game controller buttons (SDL_CONTROLLER_BUTTON_MAX in SDL 2.26).
inline constexpr int kPadButtonCount = static_cast<int>(PadButton::kCount);
// The number of axes of a 6-axis joystick (x, y, z, rx, ry, rz as the device reports them).
inline constexpr int kSixAxisCount = 6;
// The number of buttons of a 6-axis joystick.
inline constexpr int kSixAxisButtonCount = 2;

// SDL's name of an axis ("leftx", ..., "righttrigger"), as SDL_GameControllerGetStringForAxis
// returns it; "" for kCount.
const char* toString(PadAxis axis);
// SDL's name of a button ("a", ..., "touchpad"), as SDL_GameControllerGetStringForButton
// returns it; "" for kCount.
const char* toString(PadButton button);
// Sets *axis to the axis SDL calls `name`; returns false (and leaves *axis) for any other name.
bool parsePadAxis(const std::string& name, PadAxis* axis);
// Sets *button to the button SDL calls `name`; returns false (and leaves *button) otherwise.
bool parsePadButton(const std::string& name, PadButton* button);
// The axis names separated by ", ", for error messages.
std::string padAxisNameList();
// The button names separated by ", ", for error messages.
std::string padButtonNameList();
// True for the two triggers, whose range is [0, 1] (the sticks' is [-1, 1]).
bool isTrigger(PadAxis axis);

// A game controller at one instant.
struct GamepadState {
  bool connected = false;  // false: no controller (unplugged, or none opened)
  // Indexed by PadAxis. Sticks in [-1, 1], +x right and +y down (SDL's convention: +1 is the
  // stick pulled toward the user); triggers in [0, 1], 0 released [-].
  std::array<double, kPadAxisCount> axes{};
  std::array<bool, kPadButtonCount> buttons{};  // indexed by PadButton, true while held

  // The value of axis `a` [-].
  double axis(PadAxis a) const { return axes[static_cast<int>(a)]; }
  // True while button `b` is held.
  bool button(PadButton b) const { return buttons[static_cast<int>(b)]; }
};

// A 6-axis joystick (e.g. a SpaceMouse seen as a joystick) at one instant.
struct SixAxisState {
  bool connected = false;                          // false: no such device
  std::array<double, kSixAxisCount> axes{};        // the device's axes 0..5, each in [-1, 1] [-]
  std::array<bool, kSixAxisButtonCount> buttons{};  // true while held
};

}  // namespace glissade
