#include "input/gamepad_state.h"

namespace glissade {
namespace {

// SDL's strings (SDL_gamecontroller.c, map_StringForControllerAxis and ...Button)
constexpr std::array<const char*, kPadAxisCount> kAxisNames = {
    "leftx", "lefty", "rightx", "righty", "lefttrigger", "righttrigger"};
constexpr std::array<const char*, kPadButtonCount> kButtonNames = {
    "a",         "b",          "x",            "y",             "back",    "guide",
    "start",     "leftstick",  "rightstick",   "leftshoulder",  "rightshoulder",
    "dpup",      "dpdown",     "dpleft",       "dpright",       "misc1",   "paddle1",
    "paddle2",   "paddle3",    "paddle4",      "touchpad"};

template <std::size_t N>
std::string joinNames(const std::array<const char*, N>& names) {
  std::string out;
  for (const char* name : names) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

}  // namespace

const char* toString(PadAxis axis) {
  const int i = static_cast<int>(axis);
  return i >= 0 && i < kPadAxisCount ? kAxisNames[i] : "";
}

const char* toString(PadButton button) {
  const int i = static_cast<int>(button);
  return i >= 0 && i < kPadButtonCount ? kButtonNames[i] : "";
}

bool parsePadAxis(const std::string& name, PadAxis* axis) {
  for (int i = 0; i < kPadAxisCount; ++i) {
    if (name == kAxisNames[i]) {
      *axis = static_cast<PadAxis>(i);
      return true;
    }
  }
  return false;
}

bool parsePadButton(const std::string& name, PadButton* button) {
  for (int i = 0; i < kPadButtonCount; ++i) {
    if (name == kButtonNames[i]) {
      *button = static_cast<PadButton>(i);
      return true;
    }
  }
  return false;
}

std::string padAxisNameList() { return joinNames(kAxisNames); }

std::string padButtonNameList() { return joinNames(kButtonNames); }

bool isTrigger(PadAxis axis) {
  return axis == PadAxis::kLeftTrigger || axis == PadAxis::kRightTrigger;
}

}  // namespace glissade
