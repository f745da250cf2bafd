// What a game controller and a 6-axis joystick do: which axes and buttons drive which twist
// component, how the sticks are shaped, which buttons trigger actions. Read from
// assets/input/*.yaml (schema: assets/input/README.md).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "input/gamepad_state.h"

namespace glissade {

// The number of twist components [vx vy vz wx wy wz] (world-aligned).
inline constexpr int kTwistComponentCount = 6;

// The name of twist component i ("vx", "vy", "vz", "wx", "wy", "wz"); "" out of range.
const char* twistComponentName(int i);

// The part of the twist a command may move in: translation only, rotation only, or both.
enum class CommandSpace { kTranslation, kRotation, kBoth };

// "translation", "rotation" or "both".
const char* toString(CommandSpace space);
// Sets *space from its name; returns false (and leaves *space) for any other name.
bool parseCommandSpace(const std::string& name, CommandSpace* space);

// One contribution to a twist component: a shaped axis times `scale`, or a button worth
// `scale` while held (0 otherwise).
struct PadSource {
  // Whether the source is an axis or a button.
  enum class Kind { kAxis, kButton };
  Kind kind = Kind::kAxis;
  PadAxis axis = PadAxis::kLeftX;    // the source when kind is kAxis
  PadButton button = PadButton::kA;  // the source when kind is kButton
  // The fraction of the maximum speed at full input, in [-1, 1]; its sign is the direction [-].
  double scale = 1.0;

  // Field-by-field equality.
  bool operator==(const PadSource&) const = default;
};

// One contribution of a 6-axis joystick to a twist component: its shaped axis times `scale`.
struct SixAxisSource {
  int axis = 0;        // the device's axis, 0..5
  double scale = 1.0;  // fraction of the maximum speed at full input, in [-1, 1] [-]

  // Field-by-field equality.
  bool operator==(const SixAxisSource&) const = default;
};

// The buttons of the actions; an empty optional leaves an action unmapped. Actions fire on the
// press edge only.
struct PadActions {
  std::optional<PadButton> toggle_space;  // cycles translation -> rotation -> both
  std::optional<PadButton> next_mode;     // the GUI's next filter mode
  std::optional<PadButton> reset;         // the GUI's scene reset
  std::optional<PadButton> pause;         // the GUI's pause
  std::optional<PadButton> slower;        // divides the speed scale by speed_step
  std::optional<PadButton> faster;        // multiplies the speed scale by speed_step

  // Field-by-field equality.
  bool operator==(const PadActions&) const = default;
};

// How a 6-axis joystick drives the twist. Each axis has a scalar dead zone and expo of its own
// (a SpaceMouse's six axes are independent).
struct SixAxisMapping {
  std::array<std::vector<SixAxisSource>, kTwistComponentCount> twist;  // sources per component
  double dead_zone = 0.1;  // |axis| below it gives zero, in [0, 0.9] [-]
  double expo = 0.3;       // output = (1 - expo) m + expo m^3 after the dead zone, in [0, 1] [-]

  // Field-by-field equality.
  bool operator==(const SixAxisMapping&) const = default;
};

// What a game controller (and a 6-axis joystick) does. Each twist component is the sum of its
// sources, times max_linear_speed (vx vy vz) or max_angular_speed (wx wy wz), times the speed
// scale. A default-constructed mapping has the default limits and shaping but no sources and
// no actions; defaultGamepadMapping() adds those.
struct GamepadMapping {
  std::array<std::vector<PadSource>, kTwistComponentCount> twist;  // sources per component
  // A stick's (x, y) vector with a norm below dead_zone gives zero; above it the norm rises
  // continuously from 0 to 1 at full deflection (radial, per stick), in [0, 0.9] [-].
  double dead_zone = 0.2;
  double trigger_dead_zone = 0.1;  // a trigger below it gives zero, in [0, 0.9] [-]
  // Applied to the magnitude m after the dead zone: (1 - expo) m + expo m^3, in [0, 1] [-].
  double expo = 0.3;
  double max_linear_speed = 0.15;  // at full input and speed scale 1, in (0, 2] [m/s]
  double max_angular_speed = 0.6;  // at full input and speed scale 1, in (0, 6] [rad/s]
  CommandSpace initial_space = CommandSpace::kBoth;  // the space before any toggle
  double speed_step = 1.25;      // factor of one slower or faster press, in (1, 4] [-]
  double min_speed_scale = 0.1;  // the speed scale's lower bound, in (0, 1] [-]
  double max_speed_scale = 2.0;  // the speed scale's upper bound, in [1, 10] [-]
  PadActions actions;            // buttons of the actions
  SixAxisMapping six_axis;       // the 6-axis joystick

  // Field-by-field equality.
  bool operator==(const GamepadMapping&) const = default;
};

// The mapping of assets/input/default.yaml, for common pads (Xbox, PlayStation, Switch layouts
// as SDL names them): left stick vx (right +) and vy (forward +), triggers vz (right up, left
// down), right stick wx and wy, shoulders wz; y toggles the space, x next mode, back reset,
// start pause, d-pad down/up slower/faster.
GamepadMapping defaultGamepadMapping();

// Reads a mapping file. Every field is optional and replaces the default's (a twist component
// given as [] has no source; an action given as none is unmapped). Any mistake, an unknown key
// included, is an InputError "FILE:LINE: FIELD: VALUE: expected ...".
GamepadMapping loadGamepadMapping(const std::string& path);

}  // namespace glissade
