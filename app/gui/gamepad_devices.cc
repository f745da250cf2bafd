#include "gui/gamepad_devices.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace glissade {

double scaleAxis(Sint16 value, bool trigger) {
  // SDL's range is [-32768, 32767]: full deflection one way reads -1.00003
  const double v = std::max(-1.0, value / 32767.0);
  return trigger ? std::max(0.0, v) : v;
}

GamepadDevices::~GamepadDevices() {
  if (pad_ != nullptr) SDL_GameControllerClose(pad_);
  if (six_axis_ != nullptr) SDL_JoystickClose(six_axis_);
  detachVirtual();
}

void GamepadDevices::openPresent() {
  for (int i = 0; i < SDL_NumJoysticks(); ++i) {
    if (SDL_IsGameController(i)) {
      openController(i);
    } else {
      openSixAxis(i);
    }
  }
}

void GamepadDevices::openController(int device_index) {
  if (pad_ != nullptr) return;  // one controller drives the arm; others wait
  pad_ = SDL_GameControllerOpen(device_index);
  if (pad_ != nullptr) {
    pad_id_ = SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(pad_));
  }
}

namespace {

// True for 3Dconnexion's devices (SpaceMouse, SpaceNavigator): their own vendor ID, or
// Logitech's with the product range 3Dconnexion used. An unknown game pad with six axes is not
// one: its triggers rest at -1 and would command a full twist.
bool isSixAxisDevice(int device_index) {
  const Uint16 vendor = SDL_JoystickGetDeviceVendor(device_index);
  const Uint16 product = SDL_JoystickGetDeviceProduct(device_index);
  return vendor == 0x256f || (vendor == 0x046d && product >= 0xc603 && product <= 0xc640);
}

}  // namespace

void GamepadDevices::openSixAxis(int device_index) {
  if (six_axis_ != nullptr || SDL_IsGameController(device_index)) return;
  if (!isSixAxisDevice(device_index)) return;
  SDL_Joystick* joystick = SDL_JoystickOpen(device_index);
  if (joystick == nullptr) return;
  if (SDL_JoystickNumAxes(joystick) >= kSixAxisCount) {
    six_axis_ = joystick;
    six_axis_id_ = SDL_JoystickInstanceID(joystick);
  } else {
    SDL_JoystickClose(joystick);
  }
}

bool GamepadDevices::handleEvent(const SDL_Event& event) {
  switch (event.type) {
    case SDL_CONTROLLERDEVICEADDED:
      if (pad_ == nullptr) {
        openController(event.cdevice.which);
        return true;
      }
      return false;
    case SDL_CONTROLLERDEVICEREMOVED:
      if (pad_ != nullptr && event.cdevice.which == pad_id_) {
        SDL_GameControllerClose(pad_);
        pad_ = nullptr;
        pad_id_ = -1;
        // another controller still plugged in takes over
        for (int i = 0; i < SDL_NumJoysticks() && pad_ == nullptr; ++i) {
          if (SDL_IsGameController(i)) openController(i);
        }
        return true;
      }
      return false;
    case SDL_JOYDEVICEADDED:
      if (!SDL_IsGameController(event.jdevice.which)) {
        openSixAxis(event.jdevice.which);
        return six_axis_ != nullptr;
      }
      return false;
    case SDL_JOYDEVICEREMOVED:
      if (six_axis_ != nullptr && event.jdevice.which == six_axis_id_) {
        SDL_JoystickClose(six_axis_);
        six_axis_ = nullptr;
        six_axis_id_ = -1;
        return true;
      }
      return false;
    default:
      return false;
  }
}

GamepadState GamepadDevices::padState() const {
  GamepadState state;
  if (pad_ == nullptr) return state;
  state.connected = true;
  for (int a = 0; a < kPadAxisCount; ++a) {
    state.axes[a] = scaleAxis(
        SDL_GameControllerGetAxis(pad_, static_cast<SDL_GameControllerAxis>(a)),
        isTrigger(static_cast<PadAxis>(a)));
  }
  for (int b = 0; b < kPadButtonCount && b < SDL_CONTROLLER_BUTTON_MAX; ++b) {
    state.buttons[b] =
        SDL_GameControllerGetButton(pad_, static_cast<SDL_GameControllerButton>(b)) != 0;
  }
  return state;
}

SixAxisState GamepadDevices::sixAxisState() const {
  SixAxisState state;
  if (six_axis_ == nullptr) return state;
  state.connected = true;
  for (int a = 0; a < kSixAxisCount; ++a) {
    state.axes[a] = scaleAxis(SDL_JoystickGetAxis(six_axis_, a), false);
  }
  const int buttons = std::min(SDL_JoystickNumButtons(six_axis_), kSixAxisButtonCount);
  for (int b = 0; b < buttons; ++b) state.buttons[b] = SDL_JoystickGetButton(six_axis_, b) != 0;
  return state;
}

std::string GamepadDevices::padName() const {
  if (pad_ == nullptr) return "";
  const char* name = SDL_GameControllerName(pad_);
  return name != nullptr ? name : "game controller";
}

bool GamepadDevices::attachVirtual(std::string* error) {
  if (virtual_index_ >= 0) return true;
  SDL_VirtualJoystickDesc desc;
  SDL_zero(desc);
  desc.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
  desc.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
  desc.naxes = SDL_CONTROLLER_AXIS_MAX;
  desc.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
  desc.name = "glissade virtual gamepad";
  const int index = SDL_JoystickAttachVirtualEx(&desc);
  if (index < 0) {
    *error = SDL_GetError();
    return false;
  }
  // SDL's own mapping of a virtual controller leaves out the touchpad button (2.26 and 2.32
  // alike): give it a full one-to-one mapping, once for the GUID with its CRC characters zeroed
  // (what SDL 2.26, Debian 12, matches) and once for the exact GUID (what 2.32, Debian 13,
  // prefers to its own mapping)
  char guid[64];
  SDL_JoystickGetGUIDString(SDL_JoystickGetDeviceGUID(index), guid, sizeof guid);
  std::string body = std::string(",") + desc.name + ",";
  for (int b = 0; b < SDL_CONTROLLER_BUTTON_MAX; ++b) {
    body += std::string(SDL_GameControllerGetStringForButton(
                static_cast<SDL_GameControllerButton>(b))) + ":b" + std::to_string(b) + ",";
  }
  for (int a = 0; a < SDL_CONTROLLER_AXIS_MAX; ++a) {
    body += std::string(SDL_GameControllerGetStringForAxis(
                static_cast<SDL_GameControllerAxis>(a))) + ":a" + std::to_string(a) + ",";
  }
  std::string zeroed = guid;
  for (int i = 4; i < 8; ++i) zeroed[i] = '0';
  SDL_GameControllerAddMapping((zeroed + body).c_str());
  SDL_GameControllerAddMapping((std::string(guid) + body).c_str());
  virtual_ = SDL_JoystickOpen(index);
  if (virtual_ == nullptr) {
    *error = SDL_GetError();
    SDL_JoystickDetachVirtual(index);
    return false;
  }
  virtual_index_ = index;
  return true;
}

void GamepadDevices::followVirtual(const GamepadState& wanted) {
  if (wanted.connected && !virtualAttached()) {
    std::string error;
    if (!attachVirtual(&error)) throw std::runtime_error("SDL refused the virtual game controller: " + error);
  } else if (!wanted.connected && virtualAttached()) {
    detachVirtual();
  }
  if (virtualAttached()) setVirtual(wanted);
}

void GamepadDevices::detachVirtual() {
  if (virtual_index_ < 0) return;
  // the device index may have moved as devices came and went: find ours by instance
  const SDL_JoystickID id = SDL_JoystickInstanceID(virtual_);
  SDL_JoystickClose(virtual_);
  virtual_ = nullptr;
  for (int i = 0; i < SDL_NumJoysticks(); ++i) {
    if (SDL_JoystickGetDeviceInstanceID(i) == id) {
      SDL_JoystickDetachVirtual(i);
      break;
    }
  }
  virtual_index_ = -1;
}

void GamepadDevices::setVirtual(const GamepadState& state) {
  if (virtual_ == nullptr) return;
  for (int a = 0; a < kPadAxisCount; ++a) {
    // SDL maps a trigger's whole joystick range [-32768, 32767] onto [0, 1]
    const Sint16 raw =
        isTrigger(static_cast<PadAxis>(a))
            ? static_cast<Sint16>(std::lround(std::clamp(state.axes[a], 0.0, 1.0) * 65535.0) - 32768)
            : static_cast<Sint16>(std::lround(std::clamp(state.axes[a], -1.0, 1.0) * 32767.0));
    SDL_JoystickSetVirtualAxis(virtual_, a, raw);
  }
  for (int b = 0; b < kPadButtonCount && b < SDL_CONTROLLER_BUTTON_MAX; ++b) {
    SDL_JoystickSetVirtualButton(virtual_, b, state.buttons[b] ? 1 : 0);
  }
}

}  // namespace glissade
