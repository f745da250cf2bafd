// The game controllers SDL sees, with hot-plug: the first game controller drives the arm, a
// 3Dconnexion 6-axis joystick (SpaceMouse, SpaceNavigator: recognised by its vendor, since an
// unknown pad's resting triggers would read as a full twist) gives a full twist, and a virtual
// controller can be attached for tests (fed from a CSV script).
#pragma once

#include <SDL.h>

#include <string>

#include "input/gamepad_state.h"

namespace glissade {

// Owns the opened SDL devices. Main thread only (SDL's event thread).
class GamepadDevices {
 public:
  GamepadDevices() = default;
  ~GamepadDevices();
  GamepadDevices(const GamepadDevices&) = delete;
  GamepadDevices& operator=(const GamepadDevices&) = delete;

  // Opens any devices already present (call once after SDL_Init).
  void openPresent();
  // Handles SDL's device events; returns true if a controller came or went.
  bool handleEvent(const SDL_Event& event);

  // The state of the controller in use, axes scaled to [-1, 1] (triggers [0, 1]).
  GamepadState padState() const;
  // The state of the 6-axis joystick, if any.
  SixAxisState sixAxisState() const;
  // The controller's name, or "" if none is open.
  std::string padName() const;
  bool padConnected() const { return pad_ != nullptr; }

  // Attaches a virtual game controller (SDL's virtual joystick driver); it arrives through the
  // normal device-added event. Returns false with SDL's error if SDL refuses.
  bool attachVirtual(std::string* error);
  // Detaches it (it leaves through the normal device-removed event).
  void detachVirtual();
  bool virtualAttached() const { return virtual_index_ >= 0; }
  // Sets the virtual controller's axes and buttons (a real SDL event follows).
  void setVirtual(const GamepadState& state);
  // Makes the virtual controller what `wanted` says: attached or not (`connected`), and its
  // axes and buttons. Throws std::runtime_error if SDL refuses to attach it.
  void followVirtual(const GamepadState& wanted);

 private:
  void openController(int device_index);
  void openSixAxis(int device_index);

  SDL_GameController* pad_ = nullptr;
  SDL_JoystickID pad_id_ = -1;
  SDL_Joystick* six_axis_ = nullptr;
  SDL_JoystickID six_axis_id_ = -1;
  SDL_Joystick* virtual_ = nullptr;  // the handle that feeds the virtual device
  int virtual_index_ = -1;
};

// An SDL axis value as the input logic expects it: sticks in [-1, 1], triggers in [0, 1].
double scaleAxis(Sint16 value, bool trigger);

}  // namespace glissade
